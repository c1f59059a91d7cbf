// lidarmesh evaluate consistency --data D [--sequence NN] [--poses P] [--frames A:B]: the mean
// map entropy and mean plane variance of the map the poses build from the scans
// (eval/map_consistency.hpp), with no ground truth needed.

#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "pipelines/evaluation/scan_map_consistency.hpp"

namespace lidarmesh::cli {

namespace {

struct ConsistencyCliOptions {
    ScanMapConsistencyOptions run;
    std::string frames, json;
};

int evaluateConsistencyFiles(ConsistencyCliOptions& o) {
    if (!o.frames.empty()) o.run.frames = FrameRange::parse(o.frames);
    const ConsistencyMetrics m = evaluateScanMapConsistency(o.run);
    std::printf("mean map entropy     %.4f   (nats; lower is crisper)\n", m.mean_map_entropy);
    std::printf("mean plane variance  %.3e m^2\n", m.mean_plane_variance);
    std::printf(
        "evaluated            %zu of %zu map points (radius %.2f m, every %d scan%s, "
        "range %.0f m)\n",
        m.evaluated_points, m.map_points, o.run.config.radius, o.run.config.every,
        o.run.config.every == 1 ? "" : "s", o.run.config.max_range);
    if (!o.json.empty()) {
        const nlohmann::json j = {{"mean_map_entropy", m.mean_map_entropy},
                                  {"mean_plane_variance_m2", m.mean_plane_variance},
                                  {"map_points", m.map_points},
                                  {"evaluated_points", m.evaluated_points},
                                  {"radius_m", o.run.config.radius},
                                  {"every", o.run.config.every},
                                  {"max_range_m", o.run.config.max_range},
                                  {"samples", o.run.config.samples},
                                  {"min_neighbours", o.run.config.min_neighbours}};
        writeJson(o.json, j);
    }
    return 0;
}

}  // namespace

void addEvaluateConsistency(CLI::App* evaluate, Action& action) {
    auto* cmd = evaluate->add_subcommand(
        "consistency",
        "ground-truth-free map consistency: mean map entropy and mean plane variance of the "
        "map the poses build from the scans (Razlaw et al., ECMR 2015)");
    auto o = std::make_shared<ConsistencyCliOptions>();
    ConsistencyConfig& c = o->run.config;
    cmd->add_option(
           "-d,--data", o->run.data,
           "KITTI root or sequence folder, a folder of .bin/.ply/.pcd scans, or a ROS 1 bag")
        ->required()
        ->check(CLI::ExistingPath);
    cmd->add_option("-s,--sequence", o->run.sequence, "KITTI sequence, e.g. 00");
    cmd->add_option("-t,--topic", o->run.topic, "the PointCloud2 topic of a ROS bag");
    cmd->add_option("-p,--poses", o->run.poses,
                    "LiDAR-frame poses, one per frame (a run's poses.txt; KITTI 3x4 or TUM); "
                    "default: the data's ground truth")
        ->check(CLI::ExistingFile);
    cmd->add_option("-f,--frames", o->frames, "frame range A:B (B exclusive) the poses are of");
    cmd->add_option("--radius", c.radius, "neighbourhood radius [m]")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--every", c.every, "use every k-th scan")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--max-range", c.max_range,
                    "points within this range of the sensor [m], 0 = all")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--samples", c.samples, "evaluate at most this many map points")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--min-neighbours", c.min_neighbours, "skip points with fewer neighbours")
        ->check(CLI::Range(4, 1000000))
        ->capture_default_str();
    cmd->add_option("--json", o->json, "also write the figures to this JSON file");
    cmd->callback([&action, o] { action = [o] { return evaluateConsistencyFiles(*o); }; });
}

}  // namespace lidarmesh::cli
