#pragma once
// `lidarmesh run` as a library call: build the pipeline from YAML (all checks before any data
// is read), stream the frames through it, write the run folder (see run_writer.hpp).

#include <cstddef>
#include <optional>
#include <string>

#include "eval/odometry_metrics.hpp"

namespace lidarmesh {

struct FrameRange {
    std::size_t first = 0;
    std::optional<std::size_t> end;  // exclusive; nullopt = to the last frame
    // "A:B", "A:" or ":B" (half-open, like Python slices); ConfigError otherwise.
    static FrameRange parse(const std::string& text);
};

struct RunOptions {
    std::string config_file;
    std::string data;
    std::string sequence;
    std::string topic;       // the PointCloud2 topic of a ROS bag
    std::string poses_file;  // ground truth for a folder of scans or a bag
    FrameRange frames;
    std::string out_dir = "results/run";
    // > 0: write every K-th local mesh (each new registration target mesh) to
    // out_dir/local_meshes/local_mesh_<frame>.ply; 0 = none.
    int save_local_meshes = 0;
    // > 0: every K frames, the map's mesh so far to out_dir/live_mesh.ply (atomically, for
    // `lidarmesh view` to follow the run); removed when mesh.ply is written. 0 = none.
    int live_mesh = 0;
    // > 0: write a checkpoint every K frames (run_checkpoint.hpp); 0 = none.
    int checkpoint_every = 0;
    // Continue from out_dir/checkpoint/state.bin; ConfigError if there is none, or if the
    // configuration, data, frames or revision differ from the checkpoint's.
    bool resume = false;
    // Write icp_trace.csv: every ICP iteration of every frame (pipelines/odometry/icp_trace_file.hpp).
    bool icp_trace = false;
    bool progress = true;  // a progress line on an interactive terminal
    std::string command_line;
};

struct RunSummary {
    std::size_t frames = 0;
    double wall_seconds = 0.0;
    std::optional<OdometryErrors> errors;  // when the data has ground truth
    std::size_t lost_frames = 0;
    // With loop_closure: the loops proposed and accepted, and the errors of the optimised
    // poses (poses_optimized.txt) when the data has ground truth.
    bool loop_closure = false;
    std::size_t loops_found = 0, loops_accepted = 0;
    std::optional<OdometryErrors> errors_optimized;
    // Points the readers left out for NaN / Inf coordinates: in all, scans with any, most in one.
    std::size_t non_finite_dropped = 0, scans_with_non_finite = 0, non_finite_max = 0;
};

RunSummary runSequence(const RunOptions& options);

}  // namespace lidarmesh
