#pragma once
// Per-frame series of an experiment (experiment YAML `curves:`), e.g. the map memory over
// frames of PUMA's Fig. 4 or the PPM paper's plane fit on the wall: for each listed
// FILE.COLUMN, one CSV `curves/FILE.COLUMN.csv` with a row per frame and a column per run,
//   frame,<dataset>/<variant>,<dataset>/<variant>,...
// taken unchanged from the runs' memory.csv / timings.csv / map_stats.csv (an empty cell where
// a run has no such frame or column, e.g. memory.global_mesh of a point map). Written
// atomically; a column that no run has is a ConfigError naming the columns that exist.

#include <string>
#include <vector>

#include "pipelines/experiment/experiment_config.hpp"

namespace lidarmesh {

struct CurveRun {
    std::string label;    // <dataset>/<variant>
    std::string run_dir;  // absolute or relative to the working directory
};

void writeCurves(const std::string& dir, const ExperimentConfig& config,
                 const std::vector<CurveRun>& runs);

}  // namespace lidarmesh
