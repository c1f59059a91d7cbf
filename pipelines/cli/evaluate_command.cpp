// lidarmesh evaluate odometry | map: the accuracy of a finished run against ground truth.
//   evaluate odometry --est POSES... --gt POSES...   KITTI t_err / r_err (pooled over the
//                                                   sequences and per length), ATE, RPE
//   evaluate map --gt CLOUD (--mesh PLY | --cloud FILE)   accuracy, completeness, Chamfer,
//                                                   precision / recall / F-score, % beyond 3 cm,
//                                                   % of a mesh's area doubled (ghost surfaces)

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "core/config_node.hpp"
#include "core/error.hpp"
#include "eval/map_metrics.hpp"
#include "eval/odometry_metrics.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/trajectory_io.hpp"
#include "pipelines/evaluation/map_metrics_json.hpp"
#include "pipelines/evaluation/odometry_metrics_json.hpp"

namespace lidarmesh::cli {

namespace {

struct OdometryOptions {
    std::vector<std::string> estimates, truths;
    std::string json;
};

int evaluateOdometryFiles(const OdometryOptions& o) {
    if (o.estimates.size() != o.truths.size()) {
        throw ConfigError("--est names " + std::to_string(o.estimates.size()) +
                          " pose files but --gt " + std::to_string(o.truths.size()) +
                          "; give one ground truth per estimate, in the same order");
    }
    std::vector<Trajectory> est, gt;
    for (std::size_t i = 0; i < o.estimates.size(); ++i) {
        est.push_back(readPoses(o.estimates[i]));
        gt.push_back(readPoses(o.truths[i]));
        if (est.back().size() != gt.back().size()) {
            throw DataError(o.estimates[i] + " has " + std::to_string(est.back().size()) +
                            " poses but " + o.truths[i] + " has " +
                            std::to_string(gt.back().size()));
        }
    }
    const PooledOdometryErrors p = evaluateOdometryPooled(est, gt);

    std::printf("%-28s %7s %9s %9s %11s %9s %10s %10s\n", "sequence", "frames", "path m", "t_err %",
                "r_err d/100", "segments", "ATE m", "RPE m/fr");
    for (std::size_t i = 0; i < est.size(); ++i) {
        const OdometryErrors& e = p.per_sequence[i];
        std::printf("%-28s %7zu %9.1f %9.3f %11.4f %9zu %10.4f %10.4f\n", o.estimates[i].c_str(),
                    gt[i].size(), e.path_length, e.kitti_t_err, e.kitti_r_err, e.segments,
                    e.ate_rmse, e.rpe_t_mean);
    }
    if (est.size() > 1) {
        std::printf("%-28s %7s %9s %9.3f %11.4f %9zu\n", "all (pooled segments)", "", "",
                    p.kitti.t_err, p.kitti.r_err, p.kitti.segments);
    }
    if (p.kitti.segments == 0) {
        std::printf("KITTI: no 100-800 m segment fits; t_err / r_err are 0, use ATE and RPE\n");
    } else {
        std::printf("\n%9s %9s %11s %9s\n", "length m", "t_err %", "r_err d/100", "segments");
        for (const auto& l : p.per_length) {
            std::printf("%9.0f %9.3f %11.4f %9zu\n", l.length, l.errors.t_err, l.errors.r_err,
                        l.errors.segments);
        }
    }
    if (!o.json.empty()) {
        std::vector<std::size_t> frames;
        std::vector<nlohmann::json> labels;
        for (std::size_t i = 0; i < est.size(); ++i) {
            frames.push_back(gt[i].size());
            labels.push_back({{"poses", o.estimates[i]}, {"ground_truth", o.truths[i]}});
        }
        writeJson(o.json, odometryReportJson(p, frames, labels));
    }
    return 0;
}

// An option that overrides the configuration file when it is given.
template <class T>
struct Override {
    T value{};
    CLI::Option* option = nullptr;
    bool given() const { return option && option->count() > 0; }
};

struct MapOptions {
    std::string truth, mesh, cloud, config_file, json;
    Override<double> resolution, threshold, truncation_accuracy, truncation_completeness,
        far_distance, ghost_min, ghost_max, ghost_angle, ghost_patch, ghost_density;
    Override<int> samples, seed;
};

MapMetricsConfig resolveMapConfig(const MapOptions& o) {
    MapMetricsConfig c;
    if (!o.config_file.empty()) c = MapMetricsConfig::fromYaml(ConfigNode::load(o.config_file));
    const auto apply = [](const auto& flag, auto& field) {
        if (flag.given()) field = flag.value;
    };
    apply(o.resolution, c.resolution);
    apply(o.threshold, c.threshold);
    apply(o.truncation_accuracy, c.truncation_accuracy);
    apply(o.truncation_completeness, c.truncation_completeness);
    apply(o.far_distance, c.far_distance);
    apply(o.samples, c.mesh_samples);
    apply(o.seed, c.seed);
    apply(o.ghost_min, c.ghost_min);
    apply(o.ghost_max, c.ghost_max);
    apply(o.ghost_angle, c.ghost_angle);
    apply(o.ghost_patch, c.ghost_patch);
    apply(o.ghost_density, c.ghost_density);
    // Checked again with the flags applied, so a bad flag is named like a bad key.
    const std::string origin =
        o.config_file.empty() ? "command line" : o.config_file + " with the command line";
    return MapMetricsConfig::fromYaml(ConfigNode(c.toYaml(), origin, "", 0));
}

int evaluateMapFiles(const MapOptions& o) {
    MapMetricsConfig config = resolveMapConfig(o);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Eigen::Vector3d> truth = readPointCloud(o.truth);
    MapMetrics m;
    std::string model;
    if (!o.mesh.empty()) {
        const TriangleMesh mesh = readPly(o.mesh);
        if (mesh.empty()) {
            throw DataError(o.mesh + " has no faces; evaluate a point map with --cloud");
        }
        m = evaluateMesh(mesh, truth, config);
        model = o.mesh + " (" + std::to_string(mesh.triangles.size()) + " triangles, " +
                std::to_string(config.mesh_samples) + " samples)";
    } else {
        const std::vector<Eigen::Vector3d> points = readPointCloud(o.cloud);
        m = evaluateMap(points, truth, config);
        model = o.cloud + " (" + std::to_string(points.size()) + " points)";
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::printf("model         %s -> %zu points at %g m\n", model.c_str(), m.reconstruction_points,
                config.resolution);
    std::printf("ground truth  %s (%zu points) -> %zu points\n", o.truth.c_str(), truth.size(),
                m.ground_truth_points);
    std::printf("accuracy      %8.4f m   model -> ground truth, distances >= %g m dropped\n",
                m.accuracy, config.truncation_accuracy);
    std::printf("completeness  %8.4f m   ground truth -> model, clamped at %g m\n", m.completeness,
                config.truncation_completeness);
    std::printf("Chamfer-L1    %8.4f m\n", m.chamfer_l1);
    std::printf("Chamfer-L2    %8.4f m\n", m.chamfer_l2);
    std::printf("precision     %8.2f %%   of model points within %g m\n", m.precision,
                config.threshold);
    std::printf("recall        %8.2f %%   of ground-truth points within %g m\n", m.recall,
                config.threshold);
    std::printf("F-score       %8.2f %%\n", m.fscore);
    std::printf("beyond %-6g %8.2f %%   of ground-truth points farther from the model\n",
                config.far_distance, m.far_fraction);
    if (!o.mesh.empty() && config.ghost_density > 0.0) {
        std::printf(
            "doubled       %8.2f %%   of the mesh's %.0f m^2 (%.0f m^2) has a parallel "
            "surface %g-%g m behind or in front\n",
            m.doubled_surface, m.mesh_area, m.doubled_area, config.ghost_min, config.ghost_max);
    }
    std::printf("(%.1f s)\n", seconds);
    if (!o.json.empty()) {
        nlohmann::json j = {{"model", o.mesh.empty() ? o.cloud : o.mesh},
                            {"model_type", o.mesh.empty() ? "cloud" : "mesh"},
                            {"ground_truth", o.truth},
                            {"config", mapMetricsConfigJson(config)}};
        j.update(mapMetricsJson(m));
        j["seconds"] = seconds;
        writeJson(o.json, j);
    }
    return 0;
}

void addOdometry(CLI::App* parent, Action& action) {
    auto* cmd = parent->add_subcommand(
        "odometry",
        "KITTI t_err / r_err (segments of 100-800 m, pooled over all sequences, and per length), "
        "ATE after Umeyama alignment, per-frame RPE");
    auto o = std::make_shared<OdometryOptions>();
    cmd->add_option("-e,--est,--poses", o->estimates,
                    "estimated poses (KITTI 3x4 or TUM), one file per sequence")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-g,--gt", o->truths,
                    "ground-truth poses for the same frames, one file per --est, same order")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--json", o->json, "also write the metrics to this JSON file");
    cmd->callback([&action, o] { action = [o] { return evaluateOdometryFiles(*o); }; });
}

void addMap(CLI::App* parent, Action& action) {
    auto* cmd = parent->add_subcommand(
        "map",
        "accuracy, completeness, Chamfer-L1/L2, precision, recall, F-score (SHINE-Mapping / "
        "PIN-SLAM protocol, Mai City defaults), the % of ground truth beyond 3 cm and, of a "
        "mesh, the % of its area doubled by a parallel surface 0.1-0.5 m away (ghost walls)");
    auto o = std::make_shared<MapOptions>();
    cmd->add_option("-g,--gt", o->truth, "ground-truth point cloud (.ply, .pcd or KITTI .bin)")
        ->required()
        ->check(CLI::ExistingFile);
    auto* mesh = cmd->add_option("-m,--mesh", o->mesh, "a mesh (.ply), sampled uniformly")
                     ->check(CLI::ExistingFile);
    auto* cloud =
        cmd->add_option("-c,--cloud", o->cloud, "a point or surfel map (.ply, .pcd or .bin)")
            ->check(CLI::ExistingFile);
    mesh->excludes(cloud);
    cloud->excludes(mesh);
    cmd->add_option("--config", o->config_file,
                    "YAML with the keys resolution, threshold, truncation_accuracy, "
                    "truncation_completeness, far_distance, mesh_samples, seed, ghost_min, "
                    "ghost_max, ghost_angle, ghost_patch, ghost_density")
        ->check(CLI::ExistingFile);
    o->resolution.option =
        cmd->add_option("--resolution", o->resolution.value, "voxel downsampling [m], 0 = none");
    o->threshold.option =
        cmd->add_option("--threshold", o->threshold.value, "precision / recall threshold [m]");
    o->truncation_accuracy.option = cmd->add_option(
        "--truncation-accuracy", o->truncation_accuracy.value, "accuracy drops distances >= [m]");
    o->truncation_completeness.option =
        cmd->add_option("--truncation-completeness", o->truncation_completeness.value,
                        "completeness clamps distances at [m]");
    o->far_distance.option = cmd->add_option("--far-distance", o->far_distance.value,
                                             "report the % of ground truth farther than [m]");
    o->samples.option =
        cmd->add_option("--samples", o->samples.value, "uniform samples on the mesh");
    o->seed.option = cmd->add_option("--seed", o->seed.value, "seed of the mesh sampling");
    o->ghost_min.option = cmd->add_option("--ghost-min", o->ghost_min.value,
                                          "doubled surface: nearest second surface [m] (0.1)");
    o->ghost_max.option = cmd->add_option("--ghost-max", o->ghost_max.value,
                                          "doubled surface: farthest second surface [m] (0.5)");
    o->ghost_angle.option =
        cmd->add_option("--ghost-angle", o->ghost_angle.value,
                        "doubled surface: largest angle between the two normals [deg] (25)");
    o->ghost_patch.option = cmd->add_option(
        "--ghost-patch", o->ghost_patch.value,
        "doubled surface: the second surface must cover a disc of this radius [m] (0.1)");
    o->ghost_density.option =
        cmd->add_option("--ghost-density", o->ghost_density.value,
                        "doubled surface: samples per m^2 of mesh, 0 = off (20)");
    cmd->add_option("--json", o->json, "also write the metrics to this JSON file");
    cmd->callback([&action, o] {
        if (o->mesh.empty() && o->cloud.empty()) {
            throw CLI::ValidationError("evaluate map",
                                       "give the model as --mesh PLY or --cloud FILE");
        }
        action = [o] { return evaluateMapFiles(*o); };
    });
}

}  // namespace

void addEvaluateCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "evaluate",
        "accuracy of poses (odometry) or of a map (map) against ground truth, or a map's "
        "consistency without it (consistency)");
    cmd->require_subcommand(1);
    addOdometry(cmd, action);
    addMap(cmd, action);
    addEvaluateConsistency(cmd, action);
}

}  // namespace lidarmesh::cli
