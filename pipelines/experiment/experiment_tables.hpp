#pragma once
// The tables of an experiment in a paper's layout (experiment YAML `layout:`): rows and
// columns are two of variant, dataset and metric, and each value of the third is one table,
// e.g. rows: variant, columns: dataset gives PUMA's Table II (methods x sequences) once for
// t_err and once for r_err. Bold marks the best variant for the same dataset and metric (and
// the variants' group, if they have one), lower or higher being better by metric (bestCells),
// which is the best of its column whenever the rows are the variants:
//   table.md   one Markdown table per value of the third dimension, under a heading
//   table.csv  the unrounded values: <third>,<rows>,<one column per column value>
//   table.tex  one LaTeX tabular each (\textbf for the best, a rule between variant groups)
// Written atomically, like the long summary (experiment_summary.hpp).

#include <string>
#include <vector>

#include "pipelines/experiment/experiment_config.hpp"
#include "pipelines/experiment/experiment_summary.hpp"

namespace lidarmesh {

void writeLayoutTables(const std::string& dir, const ExperimentConfig& config,
                       const std::vector<SummaryRow>& rows);

}  // namespace lidarmesh
