// Experiment YAML (pipelines/experiment/experiment_config.hpp) as `lidarmesh experiment` plans it: the
// file, every variant's base pipeline through `base:` layering with its overrides, each built
// into a pipeline (planExperiment, without simulating the datasets). The input is up to four
// files (support/fuzz_files.hpp): a.yaml the experiment, b.yaml ... the pipelines it names.
#include <string>

#include "pipelines/experiment/experiment_plan.hpp"
#include "support/fuzz_files.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    // `plugins:` dlopen()s shared objects by design (tests/external_stage covers it).
    if (bytes.find("plugins") != std::string::npos) return;
    const std::string experiment = writeFiles(bytes).front();
    planExperiment(experiment, scratchDir() + "/out", false, PrepareData::Locate);
}
