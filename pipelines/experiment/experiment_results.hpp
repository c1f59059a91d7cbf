#pragma once
// The tables of an experiment from its finished runs, whichever backend ran them: the map
// metrics of each run (computed once, kept as its map_metrics.json), then summary.*, table.*
// and curves/ (experiment_summary.hpp, experiment_tables.hpp, experiment_curves.hpp). The
// same finished runs give the same bytes.

#include <filesystem>
#include <string>

#include "pipelines/experiment/experiment_plan.hpp"

namespace lidarmesh {

// Tabulates the runs whose run.json exists (the plan's `done` is read anew from the folders).
// Returns how many were tabulated.
std::size_t writeExperimentTables(const ExperimentPlan& plan);

// The last non-empty line of a log: a failed run's own error.
std::string lastLogLine(const std::filesystem::path& log);

}  // namespace lidarmesh
