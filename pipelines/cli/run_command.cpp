// lidarmesh run: odometry and mapping of one sequence with a YAML pipeline.

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli/command.hpp"
#include "pipelines/odometry/run_sequence.hpp"

namespace lidarmesh::cli {

namespace {
// `lidarmesh experiment` (local backend) starts each run with LIDARMESH_PARENT_PID set to its
// own pid: the run then dies with it, so that an experiment killed with kill -9 leaves no run
// writing into a folder that its restart would run again.
void exitWithParent() {
    const char* parent = std::getenv("LIDARMESH_PARENT_PID");
    if (parent == nullptr) return;
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != static_cast<pid_t>(std::atol(parent))) std::_Exit(1);  // already gone
}
}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
    auto* cmd =
        app.add_subcommand("run", "Run a YAML pipeline over a sequence and write its results");
    auto options = std::make_shared<RunOptions>();
    auto frames = std::make_shared<std::string>();
    cmd->add_option("-c,--config", options->config_file, "pipeline YAML (see configs/)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-d,--data", options->data,
                    "KITTI root (with sequences/NN), a KITTI sequence folder, a folder of "
                    ".bin/.ply/.pcd scans, or a ROS 1 bag (.bag, with --topic)")
        ->required()
        ->check(CLI::ExistingPath);
    cmd->add_option("-s,--sequence", options->sequence, "KITTI sequence, e.g. 00");
    cmd->add_option("-t,--topic", options->topic,
                    "the sensor_msgs/PointCloud2 topic of a ROS bag, e.g. /points (without it, "
                    "the error lists the bag's point cloud topics)");
    cmd->add_option("--poses", options->poses_file,
                    "ground-truth poses for a folder of scans or a bag (LiDAR frame, KITTI 3x4 "
                    "or TUM)");
    cmd->add_option("-f,--frames", *frames, "frame range A:B (B exclusive), e.g. 0:100");
    cmd->add_option("-o,--out", options->out_dir, "output folder")->capture_default_str();
    cmd->add_flag("--save-local-meshes", options->save_local_meshes,
                  "also write the local meshes to local_meshes/ (=K: every K-th one)");
    cmd->add_option("--live-mesh", options->live_mesh,
                    "every K frames, write the map's mesh so far to OUT/live_mesh.ply for "
                    "`lidarmesh view` (0: none; removed at the end, when mesh.ply is written)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--checkpoint-every", options->checkpoint_every,
                    "write a checkpoint every K frames into OUT/checkpoint/ (0: none)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_flag("--icp-trace", options->icp_trace,
                  "also write icp_trace.csv: every ICP iteration of every frame (pairs kept, "
                  "moved, added, dropped; cost; step)");
    cmd->add_flag("--resume", options->resume,
                  "continue the run in --out from its checkpoint (same config, data, frames)");
    cmd->footer(
        "Writes into --out: poses.txt (KITTI 3x4, LiDAR frame), config.yaml (resolved), "
        "timings.csv, memory.csv (map bytes by part), map_stats.csv (the map's per-frame figures, "
        "if it has any), run.json, and mesh.ply or map.ply. With --checkpoint-every K, also "
        "checkpoint/ while it runs (removed at the end), from which --resume continues.\n"
        "Exit codes: 0 ok, 2 usage or configuration error, 1 data or runtime error.");
    cmd->callback([&action, options, frames] {
        action = [options, frames] {
            exitWithParent();
            if (!frames->empty()) options->frames = FrameRange::parse(*frames);
            options->command_line = invocation();
            const RunSummary s = runSequence(*options);
            std::printf("%zu frames in %.2f s (%.2f Hz)", s.frames, s.wall_seconds,
                        s.wall_seconds > 0 ? s.frames / s.wall_seconds : 0.0);
            if (s.lost_frames) std::printf(", %zu frames lost track", s.lost_frames);
            std::printf("\n");
            if (s.errors) {
                const auto& e = *s.errors;
                if (e.segments > 0) {
                    std::printf("KITTI t_err %.3f %%  r_err %.4f deg/100m  (%zu segments)\n",
                                e.kitti_t_err, e.kitti_r_err, e.segments);
                }
                std::printf(
                    "ATE %.4f m  RPE per frame: t %.4f m (max %.4f)  r %.4f deg (max %.4f)  "
                    "over %.1f m\n",
                    e.ate_rmse, e.rpe_t_mean, e.rpe_t_max, e.rpe_r_mean, e.rpe_r_max,
                    e.path_length);
            }
            if (s.loop_closure) {
                std::printf("loop closure: %zu loops proposed, %zu accepted", s.loops_found,
                            s.loops_accepted);
                if (s.errors_optimized) {
                    std::printf("; optimised poses: ATE %.4f m", s.errors_optimized->ate_rmse);
                }
                std::printf("\n");
            }
            std::printf("results in %s\n", options->out_dir.c_str());
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
