// Pipeline YAML (pipelines/odometry/pipeline_config.hpp) through `base:` layering, then every stage
// built from it as `lidarmesh run` does (OdometryPipeline), which checks the stages' own keys.
// The input is up to four files (support/fuzz_files.hpp): a.yaml, and the bases it names.
#include <string>

#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pipelines/odometry/pipeline_config.hpp"
#include "support/fuzz_files.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    // `plugins:` dlopen()s shared objects by design (tests/external_stage covers it).
    if (bytes.find("plugins") != std::string::npos) return;
    const PipelineConfig config = PipelineConfig::load(writeFiles(bytes).front());
    const OdometryPipeline pipeline(config);
}
