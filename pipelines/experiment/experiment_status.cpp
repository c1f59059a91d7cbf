#include "pipelines/experiment/experiment_status.hpp"

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pipelines/experiment/experiment_results.hpp"
#include "pipelines/cluster/slurm_client.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

fs::path submissionsFile(const ExperimentPlan& plan) { return slurmDir(plan) / "submissions.json"; }

nlohmann::json readSubmissionsJson(const ExperimentPlan& plan) {
    const fs::path file = submissionsFile(plan);
    std::ifstream in(file);
    if (!in) return nlohmann::json::array();
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string() + ": not valid JSON: " + e.what());
    }
}

// Slurm's job states: still waiting, or holding CPUs.
RunState queuedState(const std::string& slurm_state) {
    return slurm_state == "PENDING" || slurm_state == "REQUEUED" || slurm_state == "SUSPENDED"
               ? RunState::Pending
               : RunState::Running;
}

std::string whyFailed(const fs::path& exit_file, const ExperimentRun& run,
                      const std::string& slurm_log) {
    std::ifstream in(exit_file);
    int code = 0;
    if (in >> code) {
        return "exit " + std::to_string(code) + ": " + lastLogLine(run.dir / "log.txt");
    }
    const std::string slurm = lastLogLine(slurm_log);
    return "no exit code recorded (killed, cancelled or out of time)" +
           (slurm.empty() ? std::string() : ": " + slurm);
}

}  // namespace

fs::path slurmDir(const ExperimentPlan& plan) { return fs::absolute(plan.dir / "slurm"); }

std::vector<SlurmSubmission> readSubmissions(const ExperimentPlan& plan) {
    std::vector<SlurmSubmission> out;
    for (const auto& j : readSubmissionsJson(plan)) {
        SlurmSubmission s;
        s.array_job = j.value("array_job", "");
        s.tables_job = j.value("tables_job", "");
        s.runs = j.value("runs", std::vector<std::size_t>());
        out.push_back(s);
    }
    return out;
}

void appendSubmission(const ExperimentPlan& plan, const SlurmSubmission& submission) {
    nlohmann::json all = readSubmissionsJson(plan);
    nlohmann::json j;
    j["array_job"] = submission.array_job;
    j["tables_job"] = submission.tables_job;
    j["runs"] = submission.runs;
    all.push_back(j);
    AtomicFile f(submissionsFile(plan).string());
    f.stream() << all.dump(2) << "\n";
    f.commit();
}

const char* runStateName(RunState state) {
    switch (state) {
        case RunState::Todo:
            return "todo";
        case RunState::Pending:
            return "pending";
        case RunState::Running:
            return "running";
        case RunState::Done:
            return "done";
        case RunState::Failed:
            return "failed";
        case RunState::Unknown:
            return "unknown";
    }
    return "?";
}

std::vector<RunStatus> readRunStatus(const ExperimentPlan& plan) {
    std::vector<RunStatus> status(plan.runs.size());
    // The latest submission of each run decides.
    for (const SlurmSubmission& s : readSubmissions(plan)) {
        for (std::size_t i : s.runs) {
            if (i >= status.size()) continue;
            status[i].job = s.array_job + "_" + std::to_string(i);
            status[i].slurm_log = (slurmDir(plan) / "logs" / (status[i].job + ".out")).string();
        }
    }
    std::string squeue_error;
    std::optional<std::map<std::string, std::string>> queued;
    bool asked = false;
    for (const ExperimentRun& run : plan.runs) {
        RunStatus& s = status[run.index];
        if (fs::exists(run.dir / "run.json")) {
            s.state = RunState::Done;
            continue;
        }
        if (s.job.empty()) continue;  // todo
        if (!asked) {
            queued = queuedJobs(&squeue_error);
            asked = true;
        }
        if (!queued) {
            s.state = RunState::Unknown;
            s.error = squeue_error;
            continue;
        }
        const auto it = queued->find(s.job);
        if (it != queued->end()) {
            s.state = queuedState(it->second);
            continue;
        }
        s.state = RunState::Failed;
        s.error = whyFailed(slurmDir(plan) / "exit" / std::to_string(run.index), run, s.slurm_log);
    }
    return status;
}

std::string failureReport(const ExperimentPlan& plan, const std::vector<RunStatus>& status) {
    std::string out;
    for (const ExperimentRun& run : plan.runs) {
        const RunStatus& s = status[run.index];
        if (s.state != RunState::Failed) continue;
        out += "\n  " + run.dir.string() + " (Slurm job " + s.job + ", log " + s.slurm_log +
               "): " + s.error;
    }
    return out;
}

}  // namespace lidarmesh
