#pragma once
// The tables of an experiment: one row per dataset x variant, one column per metric, the best
// value of each column within a dataset (and the variants' group, if they name one) in bold
// (lower or higher is better, by metric), as
//   summary.md   Markdown
//   summary.csv  the unrounded values, with each row's run folder
//   summary.tex  a LaTeX tabular (\textbf for the best)
//   summary.json every run folder with its overrides and metrics (null = not available)
// All four are written atomically, so an interrupted experiment leaves the previous ones.

#include <string>
#include <utility>
#include <vector>

#include "pipelines/experiment/experiment_config.hpp"

namespace lidarmesh {

struct SummaryRow {
    std::string dataset, variant;
    std::string run_dir;  // relative to the experiment folder
    std::string base;     // the variant's base pipeline
    std::string group;    // bold compares rows of the same dataset and group
    std::vector<std::pair<std::string, std::string>> settings;
    std::vector<double> values;  // one per metric; NaN = not available
};

// The value as the tables print it ("-" for NaN).
std::string formatMetric(const MetricInfo& metric, double value);

// Per row and metric: is it the best of its dataset and group (ties all bold)?
std::vector<std::vector<bool>> bestCells(const std::vector<MetricInfo>& metrics,
                                         const std::vector<SummaryRow>& rows);

void writeSummaries(const std::string& dir, const ExperimentConfig& config,
                    const std::vector<SummaryRow>& rows);

}  // namespace lidarmesh
