#include "pipelines/experiment/experiment_slurm.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pipelines/experiment/experiment_plan.hpp"
#include "pipelines/experiment/experiment_results.hpp"
#include "pipelines/experiment/experiment_status.hpp"
#include "pipelines/cluster/slurm_client.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

SlurmSettings mergedSettings(const SlurmSettings& yaml, const SlurmExperimentOptions& o) {
    SlurmSettings s = yaml;
    if (!o.partition.empty()) s.partition = o.partition;
    if (!o.time.empty()) s.time = o.time;
    if (!o.mem_per_run.empty()) s.mem_per_run = o.mem_per_run;
    if (o.cpus_per_run > 0) s.cpus_per_run = o.cpus_per_run;
    return s;
}

std::string joinIndices(const std::vector<std::size_t>& runs) {
    std::string out;
    for (std::size_t i : runs) out += (out.empty() ? "" : ",") + std::to_string(i);
    return out;
}

// The array's batch script: the task id selects the run's command, whose output goes to the
// run's log.txt as with the local backend; its exit code is kept in slurm/exit/<task id>.
std::string arrayScript(const ExperimentPlan& plan, const std::vector<std::size_t>& runs,
                        const SlurmSettings& settings, const std::string& executable) {
    const fs::path slurm = slurmDir(plan);
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# " << plan.config.name << ": one `lidarmesh run` per array element, task id = the "
      << "run's index (dataset-major).\n# Written by lidarmesh experiment " << plan.config.file
      << " --backend slurm.\n"
      << "#SBATCH --job-name=lidarmesh-" << plan.config.name << "\n"
      << "#SBATCH --array=" << joinIndices(runs) << "\n"
      << "#SBATCH --output=" << (slurm / "logs" / "%A_%a.out").string() << "\n"
      << "#SBATCH --chdir=" << fs::current_path().string() << "\n";
    for (const auto& o : settings.sbatchOptions()) s << "#SBATCH " << o << "\n";
    s << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
    for (std::size_t i : runs) {
        const ExperimentRun& run = plan.runs[i];
        s << "  " << i << ") run=" << shellQuote(run.dir.string()) << "\n     set --";
        for (const auto& a : runCommand(executable, plan, run)) s << " " << shellQuote(a);
        s << " ;;\n";
    }
    s << "  *) echo \"no run has index $SLURM_ARRAY_TASK_ID\"; exit 2 ;;\nesac\n"
      << "echo \"run $SLURM_ARRAY_TASK_ID: $run on $(hostname -s)\"\n"
      << "\"$@\" >\"$run/log.txt\" 2>&1\n"
      << "code=$?\n"
      << "exit_file=" << shellQuote((slurm / "exit").string()) << "/$SLURM_ARRAY_TASK_ID\n"
      << "echo \"$code\" >\"$exit_file.partial\" && mv -f \"$exit_file.partial\" \"$exit_file\"\n"
      << "echo \"exit $code\"\n"
      << "[ \"$code\" -eq 0 ] || tail -n 1 \"$run/log.txt\"\n"
      << "exit \"$code\"\n";
    return s.str();
}

// The job that writes the tables once every element has ended (whether or not it succeeded).
std::string submitTablesJob(const ExperimentPlan& plan, const SlurmExperimentOptions& o,
                            const SlurmSettings& settings, const std::string& array_job) {
    SlurmSettings one = settings;
    one.cpus_per_run = 1;
    std::vector<std::string> args{
        "--dependency=afterany:" + array_job,
        "--job-name=lidarmesh-" + plan.config.name + "-tables",
        "--output=" + (slurmDir(plan) / "logs" / "tables_%j.out").string(),
        "--chdir=" + fs::current_path().string()};
    for (const auto& a : one.sbatchOptions()) args.push_back(a);
    args.push_back("--wrap=" + shellQuote(o.executable) + " experiment " + shellQuote(o.file) +
                   " --out " + shellQuote(o.out_root) + " --tables-only");
    return sbatch(args);
}

// Polls squeue until none of the submitted elements is queued, printing each as it ends.
void waitForArray(const ExperimentPlan& plan, const std::string& array_job,
                  const std::vector<std::size_t>& runs) {
    std::set<std::size_t> left(runs.begin(), runs.end());
    std::size_t ended = 0;
    int failures_to_ask = 0;
    while (!left.empty()) {
        std::this_thread::sleep_for(std::chrono::seconds(2));
        std::string error;
        const auto queued = queuedJobs(&error);
        if (!queued) {
            if (++failures_to_ask >= 30) throw DataError("waiting for the array: " + error);
            continue;
        }
        failures_to_ask = 0;
        for (auto it = left.begin(); it != left.end();) {
            if (queued->count(array_job + "_" + std::to_string(*it))) {
                ++it;
                continue;
            }
            const ExperimentRun& run = plan.runs[*it];
            const bool done = fs::exists(run.dir / "run.json");
            std::printf("[%zu/%zu] %s %s (Slurm job %s_%zu)\n", ++ended, runs.size(),
                        run.label(plan.config).c_str(), done ? "done" : "FAILED", array_job.c_str(),
                        *it);
            std::fflush(stdout);
            it = left.erase(it);
        }
    }
}

}  // namespace

SlurmExperimentReport submitSlurmExperiment(const SlurmExperimentOptions& o) {
    if (o.executable.empty()) throw ConfigError("submitSlurmExperiment: no lidarmesh executable");
    const ExperimentPlan plan = planExperiment(o.file, o.out_root, o.force);
    const SlurmSettings settings = mergedSettings(plan.config.slurm, o);
    SlurmExperimentReport report;
    report.dir = plan.dir.string();

    // Runs still queued from an earlier submission are left to it.
    const std::vector<RunStatus> before = readRunStatus(plan);
    std::vector<std::size_t> todo;
    for (const ExperimentRun& run : plan.runs) {
        const RunState state = before[run.index].state;
        if (run.done) {
            ++report.reused;
        } else if (state == RunState::Pending || state == RunState::Running) {
            ++report.queued;
        } else if (state == RunState::Unknown) {
            throw DataError("cannot tell whether " + run.dir.string() +
                            " is still queued: " + before[run.index].error);
        } else {
            todo.push_back(run.index);
        }
    }
    if (todo.empty()) {
        if (report.queued == 0) writeExperimentTables(plan);
        return report;
    }

    const fs::path slurm = slurmDir(plan);
    fs::create_directories(slurm / "logs");
    fs::create_directories(slurm / "exit");
    for (std::size_t i : todo) {
        prepareRunFolder(plan, plan.runs[i]);
        fs::remove(plan.runs[i].dir / "log.txt");
        fs::remove(slurm / "exit" / std::to_string(i));
    }
    const fs::path script = slurm / "array.sh";
    {
        AtomicFile f(script.string());
        f.stream() << arrayScript(plan, todo, settings, o.executable);
        f.commit();
    }
    SlurmSubmission submission;
    submission.array_job = sbatch({script.string()});
    submission.runs = todo;
    report.array_job = submission.array_job;
    report.submitted = todo.size();
    if (!o.wait) {
        try {
            submission.tables_job = submitTablesJob(plan, o, settings, submission.array_job);
        } catch (const DataError&) {
            appendSubmission(plan, submission);  // the array runs all the same
            throw;
        }
        report.tables_job = submission.tables_job;
    }
    appendSubmission(plan, submission);
    std::printf("submitted %zu runs as Slurm job array %s (logs in %s)\n", todo.size(),
                submission.array_job.c_str(), (slurm / "logs").c_str());
    std::fflush(stdout);
    if (!o.wait) return report;

    waitForArray(plan, submission.array_job, todo);
    writeExperimentTables(plan);
    const std::vector<RunStatus> after = readRunStatus(plan);
    const std::string failures = failureReport(plan, after);
    for (const RunStatus& s : after) report.failed += s.state == RunState::Failed ? 1 : 0;
    if (report.failed > 0) {
        throw DataError(std::to_string(report.failed) + " of " + std::to_string(plan.runs.size()) +
                        " runs failed:" + failures);
    }
    return report;
}

}  // namespace lidarmesh
