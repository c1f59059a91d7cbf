#pragma once
// Where each run of an experiment stands (`lidarmesh experiment FILE --status`), read from the
// run folders and, for runs submitted to Slurm, from the submissions record and squeue:
//
//   OUT/NAME/slurm/submissions.json   every submission: its array job, tables job and runs
//   OUT/NAME/slurm/logs/A_I.out       Slurm's log of element I of array job A
//   OUT/NAME/slurm/exit/I             the exit code of run I's `lidarmesh run`, once it ended
//
// A run is done when its run.json exists; pending or running while its element is queued;
// failed when its element left the queue without a run.json (the error is the run's exit code
// and the last line of its log.txt, or, for an element that was killed, cancelled or ran out
// of time and so recorded no exit code, the last line of its Slurm log); todo otherwise.

#include <filesystem>
#include <string>
#include <vector>

#include "pipelines/experiment/experiment_plan.hpp"

namespace lidarmesh {

// One `sbatch --array` of an experiment.
struct SlurmSubmission {
    std::string array_job, tables_job;  // tables_job: "" with --wait
    std::vector<std::size_t> runs;      // the array's task ids = run indices
};

std::filesystem::path slurmDir(const ExperimentPlan& plan);  // OUT/NAME/slurm
std::vector<SlurmSubmission> readSubmissions(const ExperimentPlan& plan);
void appendSubmission(const ExperimentPlan& plan, const SlurmSubmission& submission);

enum class RunState { Todo, Pending, Running, Done, Failed, Unknown };
const char* runStateName(RunState state);

struct RunStatus {
    RunState state = RunState::Todo;
    std::string job;        // "A_I" if submitted to Slurm
    std::string slurm_log;  // its Slurm log
    std::string error;      // failed: why; unknown: why squeue could not tell
};

// One per plan run.
std::vector<RunStatus> readRunStatus(const ExperimentPlan& plan);

// "  DIR (Slurm job A_I, log LOG): ERROR" lines for every failed run.
std::string failureReport(const ExperimentPlan& plan, const std::vector<RunStatus>& status);

}  // namespace lidarmesh
