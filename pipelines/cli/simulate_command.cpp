// lidarmesh simulate: a simulated sequence with exact ground truth, in the KITTI layout or as a
// ROS 1 bag.

#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/config_node.hpp"
#include "core/error.hpp"
#include "pipelines/odometry/progress.hpp"
#include "sim/simulate_sequence.hpp"

namespace lidarmesh::cli {

namespace {

// An option that overrides the configuration file when it is given.
template <class T>
struct Override {
    T value{};
    CLI::Option* option = nullptr;
    explicit operator bool() const { return option && option->count() > 0; }
    const T& operator*() const { return value; }
};

struct SimulateOptions {
    std::string config_file;
    std::string out_dir;
    Override<std::string> world, sensor;
    Override<int> frames, seed;
    Override<double> noise, gt_spacing, gt_range;
    bool motion_distortion = false;
    bool dynamic = false;
    bool no_ground_truth = false;
    sim::OutputOptions output;
};

template <class T>
CLI::Option* addOverride(CLI::App* cmd, const std::string& name, Override<T>& o,
                         const std::string& help) {
    o.option = cmd->add_option(name, o.value, help);
    return o.option;
}

constexpr int kDynamicCars = 12;  // --dynamic, unless the configuration sets city.moving_cars

sim::SimulationConfig resolveConfig(const SimulateOptions& o) {
    // The file first (its errors name its lines), then the flags on top, checked again.
    sim::SimulationConfig c;
    if (!o.config_file.empty()) c = sim::readSimulationConfig(ConfigNode::load(o.config_file));
    if (o.world) c.world = *o.world;
    if (o.sensor) c.sensor = *o.sensor;
    if (o.frames) c.frames = *o.frames;
    if (o.seed) c.seed = *o.seed;
    if (o.noise) {
        if (c.isLidar()) {
            c.lidar.range_noise = *o.noise;
        } else {
            c.tof.relative_noise = *o.noise;
        }
    }
    if (o.gt_spacing) c.ground_truth.spacing = *o.gt_spacing;
    if (o.gt_range) c.ground_truth.max_range = *o.gt_range;
    if (o.no_ground_truth) c.ground_truth.enabled = false;
    if (o.motion_distortion) {
        if (!c.isLidar()) {
            throw ConfigError(
                "--motion-distortion: the ToF camera has a global shutter; use "
                "--sensor hdl64 or lidar");
        }
        c.lidar.motion_distortion = true;
    }
    if (o.dynamic) {
        if (c.world != "city") {
            throw ConfigError("--dynamic: moving cars exist in the city world only, not in '" +
                              c.world + "'");
        }
        if (c.city.moving_cars == 0) c.city.moving_cars = kDynamicCars;
    }
    const std::string origin =
        o.config_file.empty() ? "command line" : o.config_file + " with the command line";
    return sim::SimulationConfig::fromYaml(ConfigNode(c.toYaml(), origin, "", 0));
}

}  // namespace

void addSimulateCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "simulate", "Simulate a sequence (city, rural road or wall) with exact ground truth");
    auto o = std::make_shared<SimulateOptions>();
    cmd->add_option("-o,--out", o->out_dir, "output folder (KITTI layout, or drive.bag)")
        ->required();
    cmd->add_option("-c,--config", o->config_file,
                    "simulation YAML (configs/sim/*.yaml, or a simulation.yaml); flags override it")
        ->check(CLI::ExistingFile);
    addOverride(cmd, "-w,--world", o->world, "city | rural | wall (default city)")
        ->check(CLI::IsMember({"city", "rural", "wall"}));
    addOverride(cmd, "-s,--sensor", o->sensor,
                "hdl64 (KITTI's 64-beam Velodyne) | lidar (lidar.* in the config) | tof "
                "(SwissRanger-like camera); default hdl64")
        ->check(CLI::IsMember({"hdl64", "lidar", "tof"}));
    addOverride(cmd, "-n,--frames", o->frames, "number of frames (default 300)")
        ->check(CLI::Range(1, 1000000));
    addOverride(cmd, "--seed", o->seed, "random seed (default 1): same seed, same bytes")
        ->check(CLI::NonNegativeNumber);
    addOverride(cmd, "--noise", o->noise,
                "range noise sigma: metres for a LiDAR (default 0.02), a fraction of the "
                "distance for the ToF camera (default 0.01)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_flag("--motion-distortion", o->motion_distortion,
                  "cast each firing from the pose at its time and stamp every point");
    cmd->add_flag("--dynamic", o->dynamic,
                  "add cars driving the opposite lane (city; left out of the ground truth)");
    addOverride(cmd, "--gt-spacing", o->gt_spacing,
                "distance between ground-truth points, metres (default 0.05)")
        ->check(CLI::Range(0.002, 10.0));
    addOverride(cmd, "--gt-range", o->gt_range,
                "keep ground truth seen from within this range, metres (default: the sensor's)")
        ->check(CLI::Range(0.0, 1000.0));
    cmd->add_flag("--no-ground-truth", o->no_ground_truth, "skip ground_truth.ply (faster)");
    cmd->add_option("--format", o->output.format,
                    "kitti (the KITTI odometry layout) | bag (a ROS 1 bag, DIR/drive.bag, and "
                    "its ground truth DIR/poses.txt)")
        ->check(CLI::IsMember({"kitti", "bag"}))
        ->capture_default_str();
    cmd->add_option("--bag-layout", o->output.bag_layout,
                    "the bag's PointCloud2 fields: velodyne | ouster | hesai | livox | xyzi "
                    "(default: velodyne with --motion-distortion, else xyzi)")
        ->check(CLI::IsMember({"velodyne", "ouster", "hesai", "livox", "xyzi"}));
    cmd->add_option("--bag-topic", o->output.bag_topic, "the bag's point cloud topic")
        ->capture_default_str();
    cmd->footer(
        "Writes into --out: sequences/00/velodyne/NNNNNN.bin (+ timestamps/, pixels/ sidecars), "
        "sequences/00/calib.txt (identity Tr), sequences/00/times.txt, poses/00.txt (first pose "
        "identity), world.ply, ground_truth.ply and simulation.yaml (the configuration, to run "
        "again with --config). With --format bag: drive.bag (sensor_msgs/PointCloud2 on "
        "--bag-topic, frame id lidar) and poses.txt (LiDAR frame) instead of sequences/ and "
        "poses/; run it with --data DIR/drive.bag --topic /points --poses DIR/poses.txt.\n"
        "Exit codes: 0 ok, 2 usage or configuration error, 1 data or runtime error.");
    cmd->callback([&action, o] {
        action = [o] {
            const sim::SimulationConfig config = resolveConfig(*o);
            Progress progress("simulate", static_cast<std::size_t>(config.frames));
            const sim::OutputOptions output = o->output.resolved(config);
            const sim::SimulationSummary s = sim::simulateSequence(
                config, o->out_dir, [&](std::size_t done, std::size_t) { progress.update(done); },
                output);
            progress.finish();
            std::printf("simulated %zu frames (%s, %s) into %s\n", s.frames, config.world.c_str(),
                        config.sensor.c_str(), o->out_dir.c_str());
            std::printf("  %zu points (%.0f a frame), %.1f ms a scan; world %zu triangles",
                        s.points, s.frames ? double(s.points) / s.frames : 0.0,
                        s.frames ? 1e3 * s.scan_seconds / s.frames : 0.0, s.static_triangles);
            if (s.moving_objects) std::printf(", %zu moving cars", s.moving_objects);
            std::printf("\n  path %.1f m; ground truth %zu points; %.1f s in all\n", s.path_length,
                        s.ground_truth_points, s.seconds);
            if (output.format == "bag") {
                std::printf("  %s/drive.bag: topic %s, %s layout; ground truth %s/poses.txt\n",
                            o->out_dir.c_str(), output.bag_topic.c_str(), output.bag_layout.c_str(),
                            o->out_dir.c_str());
            }
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
