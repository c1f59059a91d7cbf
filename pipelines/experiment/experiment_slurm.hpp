#pragma once
// `lidarmesh experiment FILE --backend slurm`: the runs of experiment_plan.hpp that are not
// done (nor still queued from an earlier submission) become the elements of one Slurm job
// array, task id = run index, each running the run's `lidarmesh run` command unchanged
// (OUT/NAME/slurm/array.sh). The datasets are simulated first, here on the submit host. Then
// either a job that depends on the whole array (afterany) runs `lidarmesh experiment FILE
// --tables-only`, or, with --wait, this process waits for the array and writes the tables
// itself: the same writer as the local backend, so the same bytes. OUT and the data must be on
// a filesystem the compute nodes share, at the same paths, and so must the lidarmesh binary.

#include <string>

#include "pipelines/cluster/slurm_settings.hpp"

namespace lidarmesh {

struct SlurmExperimentOptions {
    std::string file;
    std::string out_root = "results";
    bool force = false;
    bool wait = false;       // wait for the array, then write the tables here
    std::string executable;  // the lidarmesh binary, at a path the compute nodes see
    // Command-line settings; empty / 0 = the experiment YAML's `slurm:` (or the cluster's).
    std::string partition, time, mem_per_run;
    int cpus_per_run = 0;
};

struct SlurmExperimentReport {
    std::string dir;
    std::string array_job, tables_job;  // "" if nothing was submitted
    std::size_t submitted = 0, reused = 0, queued = 0, failed = 0;
};

// ConfigError for a bad experiment; DataError if sbatch fails, or (--wait) if a run failed,
// naming each failed run's folder, Slurm log and error.
SlurmExperimentReport submitSlurmExperiment(const SlurmExperimentOptions& options);

}  // namespace lidarmesh
