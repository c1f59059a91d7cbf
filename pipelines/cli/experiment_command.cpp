// lidarmesh experiment: every dataset x variant of an experiment YAML, and its tables, here
// (--workers N) or on a Slurm cluster (--backend slurm); --status says where each run stands.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "pipelines/experiment/experiment.hpp"
#include "pipelines/experiment/experiment_plan.hpp"
#include "pipelines/experiment/experiment_results.hpp"
#include "pipelines/experiment/experiment_slurm.hpp"
#include "pipelines/experiment/experiment_status.hpp"

namespace lidarmesh::cli {

namespace {

struct ExperimentArgs {
    ExperimentOptions local;
    SlurmExperimentOptions slurm;
    std::string backend = "local";
    bool status = false, tables_only = false;
};

int printStatus(const ExperimentArgs& a) {
    const ExperimentPlan plan =
        planExperiment(a.local.file, a.local.out_root, false, PrepareData::Locate);
    const std::vector<RunStatus> status = readRunStatus(plan);
    std::size_t counts[6] = {};
    for (const ExperimentRun& run : plan.runs) {
        const RunStatus& s = status[run.index];
        ++counts[static_cast<int>(s.state)];
        std::printf("%-8s %s", runStateName(s.state), run.label(plan.config).c_str());
        if (!s.job.empty()) std::printf("  (Slurm job %s)", s.job.c_str());
        std::printf("\n");
        if (s.state == RunState::Failed) {
            std::printf("         log %s\n         %s\n", s.slurm_log.c_str(), s.error.c_str());
        } else if (s.state == RunState::Unknown) {
            std::printf("         %s\n", s.error.c_str());
        }
    }
    std::printf(
        "%s: %zu done, %zu running, %zu pending, %zu failed, %zu todo", plan.dir.c_str(),
        counts[static_cast<int>(RunState::Done)], counts[static_cast<int>(RunState::Running)],
        counts[static_cast<int>(RunState::Pending)], counts[static_cast<int>(RunState::Failed)],
        counts[static_cast<int>(RunState::Todo)]);
    if (counts[static_cast<int>(RunState::Unknown)]) {
        std::printf(", %zu unknown", counts[static_cast<int>(RunState::Unknown)]);
    }
    std::printf(" of %zu runs\n", plan.runs.size());
    return 0;
}

// What the Slurm backend's dependent job runs: the tables of the finished runs, and an error
// naming every run that failed.
int writeTablesOnly(const ExperimentArgs& a) {
    const ExperimentPlan plan =
        planExperiment(a.local.file, a.local.out_root, false, PrepareData::Locate);
    const std::size_t n = writeExperimentTables(plan);
    std::printf("%zu of %zu runs tabulated in %s/summary.md\n", n, plan.runs.size(),
                plan.dir.c_str());
    if (n == plan.runs.size()) return 0;
    const std::vector<RunStatus> status = readRunStatus(plan);
    std::string message = std::to_string(plan.runs.size() - n) + " of " +
                          std::to_string(plan.runs.size()) + " runs are not done:";
    message += failureReport(plan, status);
    for (const ExperimentRun& run : plan.runs) {
        const RunState s = status[run.index].state;
        if (s != RunState::Failed && s != RunState::Done) {
            message += "\n  " + run.dir.string() + ": " + runStateName(s);
        }
    }
    throw DataError(message);
}

int submitToSlurm(ExperimentArgs& a) {
    SlurmExperimentOptions& s = a.slurm;
    s.file = a.local.file;
    s.out_root = a.local.out_root;
    s.force = a.local.force;
    s.executable = a.local.executable;
    const SlurmExperimentReport r = submitSlurmExperiment(s);
    if (r.submitted == 0) {
        std::printf("nothing to submit: %zu runs done, %zu still queued%s\n", r.reused, r.queued,
                    r.queued ? "" : "; tables written");
    } else if (!r.tables_job.empty()) {
        std::printf(
            "%zu runs reused, %zu still queued; Slurm job %s writes the tables in %s/ when the "
            "array is done (`lidarmesh experiment %s --status` shows progress)\n",
            r.reused, r.queued, r.tables_job.c_str(), r.dir.c_str(), s.file.c_str());
    } else {
        std::printf("%zu runs done through Slurm, %zu reused; tables in %s/summary.md\n",
                    r.submitted, r.reused, r.dir.c_str());
    }
    return 0;
}

}  // namespace

void addExperimentCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "experiment", "Run an experiment YAML (datasets x variants) and write its tables");
    auto a = std::make_shared<ExperimentArgs>();
    ExperimentOptions& o = a->local;
    cmd->add_option("file", o.file, "experiment YAML (configs/experiments/*.yaml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-j,--workers", o.workers, "runs at the same time (separate processes)")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    cmd->add_option("-o,--out", o.out_root, "results root; the experiment writes OUT/NAME/")
        ->capture_default_str();
    cmd->add_flag("--force", o.force, "rerun runs that already finished (and resimulate)");
    cmd->add_option("--backend", a->backend, "where the runs run: here, or as a Slurm job array")
        ->capture_default_str()
        ->check(CLI::IsMember({"local", "slurm"}));
    cmd->add_flag("--status", a->status,
                  "show which runs are done, pending, running, failed (runs nothing)");
    cmd->add_flag("--tables-only", a->tables_only,
                  "write the tables of the finished runs (runs nothing)");
    auto* slurm = cmd->add_option_group("Slurm", "with --backend slurm; default: YAML `slurm:`");
    slurm->add_option("--partition", a->slurm.partition, "partition of the runs");
    slurm->add_option("--time", a->slurm.time, "time limit of each run (sbatch --time)");
    slurm->add_option("--cpus-per-run", a->slurm.cpus_per_run, "CPUs of each run")
        ->check(CLI::Range(1, 4096));
    slurm->add_option("--mem-per-run", a->slurm.mem_per_run, "memory of each run (sbatch --mem)");
    slurm->add_flag("--wait", a->slurm.wait,
                    "wait for the array and write the tables here (else a dependent job does)");
    cmd->footer(
        "Writes OUT/NAME/<dataset>/<variant>/ (a `lidarmesh run` folder with pipeline.yaml, "
        "log.txt, map_metrics.json), OUT/NAME/data/<dataset>/ (simulated data) and "
        "OUT/NAME/summary.{md,csv,tex,json} (with `layout:` also table.{md,csv,tex}, with "
        "`curves:` curves/*.csv). Runs whose run.json exists are reused, so an "
        "interrupted experiment continues where it stopped. With --backend slurm, each run "
        "not done is one element of a Slurm job array (OUT/NAME/slurm/: the script, logs, "
        "submissions); OUT, the data and this binary must be on a filesystem the nodes share.\n"
        "Exit codes: 0 ok, 2 usage or configuration error, 1 data or runtime error.");
    cmd->callback([&action, a] {
        action = [a] {
            a->local.executable = std::filesystem::read_symlink("/proc/self/exe").string();
            if (a->status) return printStatus(*a);
            if (a->tables_only) return writeTablesOnly(*a);
            if (a->backend == "slurm") return submitToSlurm(*a);
            const ExperimentReport r = runExperiment(a->local);
            std::printf("%zu runs done, %zu reused, in %.1f s; tables in %s/summary.md\n", r.ran,
                        r.reused, r.seconds, r.dir.c_str());
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
