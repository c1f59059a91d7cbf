#pragma once
// What an experiment will do, shared by every backend (experiment.hpp runs it here,
// experiment_slurm.hpp through Slurm): the checked variants, the datasets (simulated into
// OUT/NAME/data/ first), and the runs, dataset-major, each with the `lidarmesh run` command
// line that makes it. Both backends run exactly these commands, so their run folders and
// tables are alike.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "pipelines/experiment/experiment_config.hpp"

namespace lidarmesh {

// The data one `lidarmesh run` reads.
struct RunData {
    std::string data, sequence, frames, ground_truth;
};

struct ExperimentRun {
    std::size_t index = 0;  // dataset * variants + variant; a Slurm array element's task id
    std::size_t dataset = 0, variant = 0;
    std::filesystem::path dir;  // OUT/NAME/<dataset>/<variant>
    bool done = false;          // run.json exists (and not --force)
    bool resume = false;        // not done, and its checkpoint exists (and not --force)

    std::string label(const ExperimentConfig& config) const;  // <dataset>/<variant>
};

struct ExperimentPlan {
    ExperimentConfig config;
    std::vector<std::string> pipelines;  // per variant: the resolved pipeline.yaml text
    std::filesystem::path dir;           // OUT/NAME
    std::vector<RunData> data;           // per dataset
    std::vector<ExperimentRun> runs;
};

enum class PrepareData { Simulate, Locate };

// Loads and checks the experiment (ConfigError naming the variant or key). With Simulate,
// datasets not simulated yet are simulated now; with Locate, only their folders are named (for
// reading the results of runs that used them). `force` marks every run as not done.
ExperimentPlan planExperiment(const std::string& file, const std::string& out_root, bool force,
                              PrepareData prepare = PrepareData::Simulate);

// Readies the run's folder for a (re)run: no run.json or map metrics of an earlier run, and the
// variant's pipeline.yaml in place.
void prepareRunFolder(const ExperimentPlan& plan, const ExperimentRun& run);

// A YAML tree as block-style text with a final newline (pipeline.yaml, and the settings the
// results record beside their figures).
std::string emitYaml(const YAML::Node& node);

// argv of the run: `executable run -c DIR/pipeline.yaml -d DATA -s SEQ -o DIR [-f FRAMES]
// [--checkpoint-every K] [--resume]` (--resume when an unfinished run left a checkpoint).
// Its output goes to DIR/log.txt.
std::vector<std::string> runCommand(const std::string& executable, const ExperimentPlan& plan,
                                    const ExperimentRun& run);

}  // namespace lidarmesh
