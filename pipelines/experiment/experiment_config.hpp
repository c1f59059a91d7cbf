#pragma once
// The YAML of an experiment (`lidarmesh experiment FILE`): datasets x variants of one base
// pipeline, and the metrics to tabulate. Every key is checked; errors name the file and line.
//
//   datasets:                      # each simulated once, or read from a KITTI folder
//     - {name: city, simulate: {world: city, sensor: hdl64, frames: 30, seed: 1}}
//     - {name: kitti00, kitti: /data/kitti, sequence: "00", frames: "0:100"}
//   base: ../frame_to_map.yaml     # pipeline YAML, relative to this file
//   variants:                      # optional: named sets of dotted-key overrides, each on the
//     - {name: p2pl, overrides: {registration.metric.type: point_to_plane}}   # top-level base
//     - {name: tsdf, base: ../baselines/tsdf.yaml}   # or on its own base pipeline
//     - {name: tsdf_gt, group: ground_truth, ...}   # bold compares variants of a group only
//   grid:                          # optional: the cartesian product of the listed values
//     registration.metric.type: [point_to_plane, plane_to_plane]
//   metrics: [ate_rmse_m, registration_ms, map_bytes, fscore_percent]
//   map_metrics: {resolution: 0.05}  # optional: eval/map_metrics.hpp settings
//   consistency: {every: 5}          # optional: eval/map_consistency.hpp settings
//   layout: {rows: variant, columns: dataset}  # optional: the paper's tables (table.md, ...)
//   curves: [memory.map_bytes]     # optional: per-frame columns of the runs' CSV files
//   slurm: {partition: cpu, cpus_per_run: 4}  # optional: --backend slurm (slurm_settings.hpp)
//   checkpoint: {every: 50}        # optional: each run checkpoints every K frames, and a run
//                                  # left unfinished continues from its checkpoint (--resume)
//
// With both `variants` and `grid`, every variant is combined with every grid point.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "eval/map_consistency.hpp"
#include "eval/map_metrics.hpp"
#include "pipelines/cluster/slurm_settings.hpp"
#include "sim/simulation_config.hpp"

namespace lidarmesh {

struct ExperimentDataset {
    std::string name;
    bool simulated = false;
    sim::SimulationConfig simulation;  // simulated
    std::string kitti;                 // real: KITTI root (absolute or relative to the file)
    std::string sequence = "00";
    std::string frames;                           // "A:B", "" = all
    std::string ground_truth;                     // optional cloud for map metrics (real data)
    std::string kitti_where, ground_truth_where;  // file:line of the keys, for errors
};

struct ExperimentVariant {
    std::string name;
    std::string base;      // resolved path of its base pipeline (the experiment's by default)
    std::string group;     // the best value is bold among the variants of the same group
    YAML::Node overrides;  // nested map built from the dotted keys
    std::vector<std::pair<std::string, std::string>> settings;  // dotted key, value (for the table)
};

// A metric column: where it comes from and which way is better.
struct MetricInfo {
    std::string name;
    int better = 0;  // -1 lower, +1 higher, 0 neither
    bool map_metric = false;
};
// The known columns, in a fixed order (the error for an unknown one lists them).
const std::vector<MetricInfo>& knownMetrics();

// The tables in a paper's layout: two of variant | dataset | metric as rows and columns, one
// table per value of the third (e.g. rows: variant, columns: dataset: one table per metric,
// as PUMA's Table II has the sequences as columns).
struct TableLayout {
    std::string rows, columns;  // both empty: only the long summary
    bool enabled() const { return !rows.empty(); }
    // The dimension that is neither rows nor columns.
    std::string tables() const;
};

// A per-frame series to collect from every run: column `column` of the run's `file`
// (memory.csv, timings.csv or map_stats.csv), named "<file stem>.<column>" in the YAML.
struct CurveSpec {
    std::string name;  // e.g. memory.map_bytes; written to curves/<name>.csv
    std::string file;  // e.g. memory.csv
    std::string column;
};

struct ExperimentConfig {
    std::string file;
    std::string name;  // the file's stem
    std::vector<ExperimentDataset> datasets;
    std::string base;  // resolved path of the base pipeline ("" if every variant has its own)
    std::vector<ExperimentVariant> variants;
    std::vector<MetricInfo> metrics;
    MapMetricsConfig map_metrics;
    ConsistencyConfig consistency;
    TableLayout layout;
    std::vector<CurveSpec> curves;
    SlurmSettings slurm;
    int checkpoint_every = 0;  // checkpoint: {every: K}; 0 = runs write no checkpoints

    bool needsMapMetrics() const;
    bool needsConsistency() const;  // mean_map_entropy or mean_plane_variance_m2 asked for
    // ConfigError naming the file, line and key for anything unknown or ill-typed.
    static ExperimentConfig load(const std::string& file);
};

// {"a.b.c": v} -> {a: {b: {c: v}}}, merged into `tree`.
void setDotted(YAML::Node& tree, const std::string& dotted_key, const YAML::Node& value);

}  // namespace lidarmesh
