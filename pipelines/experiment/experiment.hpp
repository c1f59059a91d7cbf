#pragma once
// `lidarmesh experiment FILE` as a library call: every dataset x variant of an experiment YAML
// (experiment_config.hpp), run in parallel, resumable, and tabulated (experiment_summary.hpp):
//
//   OUT/NAME/data/<dataset>/             a simulated dataset (simulated once, then reused)
//   OUT/NAME/<dataset>/<variant>/        a run folder (run_writer.hpp) plus
//       pipeline.yaml                    the base pipeline with the variant's overrides
//       log.txt                          the run's output
//       map_metrics.json                 when the experiment asks for map metrics
//   OUT/NAME/summary.{md,csv,tex,json}
//   OUT/NAME/table.{md,csv,tex}          with `layout:`, the paper's layout (experiment_tables.hpp)
//   OUT/NAME/curves/FILE.COLUMN.csv      with `curves:`, per-frame series (experiment_curves.hpp)
//
// Each run is a separate `lidarmesh run` process: the pipeline and its TBB pool are per
// process, so runs cannot disturb each other, a crash loses one run only, and Ctrl-C (sent to
// the whole process group) stops them all. A run counts as done when its run.json exists: the
// run writer puts it into place (atomic rename) after everything else, so an interrupted
// experiment reruns exactly the unfinished runs.
//
// The runs and their command lines come from experiment_plan.hpp and the tables from
// experiment_results.hpp, which the Slurm backend (experiment_slurm.hpp) shares.
//
// All variants are checked (the base pipeline with the overrides, built as a pipeline) before
// anything is simulated or run: a bad override is one ConfigError naming the key.

#include <cstddef>
#include <string>

namespace lidarmesh {

struct ExperimentOptions {
    std::string file;
    std::string out_root = "results";
    int workers = 1;
    bool force = false;      // rerun runs that are done
    std::string executable;  // the lidarmesh binary, invoked as `lidarmesh run ...` per run
};

struct ExperimentReport {
    std::string dir;  // OUT/NAME
    std::size_t ran = 0, reused = 0, failed = 0;
    double seconds = 0.0;
};

// ConfigError for a bad experiment or variant; DataError (after the summary of the runs that
// did finish is written) if a run failed.
ExperimentReport runExperiment(const ExperimentOptions& options);

}  // namespace lidarmesh
