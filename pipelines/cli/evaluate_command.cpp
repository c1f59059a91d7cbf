// lidarmesh evaluate: odometry errors of a trajectory against ground truth.

#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "eval/odometry_metrics.hpp"
#include "io/atomic_file.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh::cli {

void addEvaluateCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "evaluate", "KITTI t_err / r_err, ATE and per-frame RPE of poses against ground truth");
    auto poses = std::make_shared<std::string>();
    auto truth = std::make_shared<std::string>();
    auto json = std::make_shared<std::string>();
    cmd->add_option("-p,--poses", *poses, "estimated poses (KITTI 3x4 or TUM)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-g,--gt", *truth, "ground-truth poses, same frames (KITTI 3x4 or TUM)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--json", *json, "also write the metrics to this JSON file");
    cmd->callback([&action, poses, truth, json] {
        action = [poses, truth, json] {
            const Trajectory est = readPoses(*poses);
            const Trajectory gt = readPoses(*truth);
            const OdometryErrors e = evaluateOdometry(est, gt);
            std::printf("frames %zu, path %.1f m\n", gt.size(), e.path_length);
            if (e.segments > 0) {
                std::printf("KITTI t_err %.3f %%  r_err %.4f deg/100m  (%zu segments)\n",
                            e.kitti_t_err, e.kitti_r_err, e.segments);
            } else {
                std::printf("KITTI: no 100-800 m segment fits in %.1f m of path\n", e.path_length);
            }
            std::printf("ATE %.4f m  RPE t %.4f m/frame (max %.4f)  r %.4f deg/frame (max %.4f)\n",
                        e.ate_rmse, e.rpe_t_mean, e.rpe_t_max, e.rpe_r_mean, e.rpe_r_max);
            if (!json->empty()) {
                const nlohmann::json j = {{"poses", *poses},
                                          {"ground_truth", *truth},
                                          {"frames", gt.size()},
                                          {"kitti_t_err_percent", e.kitti_t_err},
                                          {"kitti_r_err_deg_per_100m", e.kitti_r_err},
                                          {"kitti_segments", e.segments},
                                          {"ate_rmse_m", e.ate_rmse},
                                          {"rpe_t_mean_m", e.rpe_t_mean},
                                          {"rpe_r_mean_deg", e.rpe_r_mean},
                                          {"path_length_m", e.path_length}};
                AtomicFile f(*json);
                f.stream() << j.dump(2) << "\n";
                f.commit();
            }
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
