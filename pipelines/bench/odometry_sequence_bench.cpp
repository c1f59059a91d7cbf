#include "bench/odometry_sequence_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "eval/odometry_metrics.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "sim/simulator.hpp"

namespace lidarmesh::bench {

namespace {

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(k, v.size() - 1)];
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int runOdometrySequence(const OdometrySequenceOptions& options) {
    OdometryPipeline pipeline(PipelineConfig::load(options.config));
    sim::SimulationConfig sc;
    sc.world = options.world;
    sc.sensor = options.sensor;
    sc.frames = options.frames;
    sc.seed = options.seed;
    sc.ground_truth.enabled = false;
    const sim::Simulator sim(sc);

    std::map<std::string, std::vector<double>> stage_ms;
    // The map's own per-frame figures (Map::statistics()) that are times or latencies.
    std::vector<std::string> map_figures;
    std::map<std::string, std::vector<double>> map_values;
    std::vector<double> frame_ms, iterations, pairs;
    Trajectory estimate, truth;
    double wall = 0.0;
    sim::Measurement m;
    double cpu = 0.0;  // process CPU seconds of the pipeline: steadier than wall time on a
                       // loaded machine, and what a second core would have to absorb
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        sim.frame(i, m);  // the sensor's work, not timed
        const std::clock_t cpu_start = std::clock();
        const auto start = std::chrono::steady_clock::now();
        const FrameResult r = pipeline.processFrame(m.scan);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        wall += s;
        cpu += double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        frame_ms.push_back(1e3 * s);
        iterations.push_back(r.iterations);
        pairs.push_back(static_cast<double>(r.correspondences));
        for (const auto& [stage, seconds] : r.timings.stages)
            stage_ms[stage].push_back(1e3 * seconds);
        for (const auto& [name, value] : pipeline.map().statistics()) {
            if (!endsWith(name, "_ms") && !endsWith(name, "_scans")) continue;
            if (map_values.count(name) == 0) map_figures.push_back(name);
            map_values[name].push_back(value);
        }
        estimate.poses.push_back(r.pose);
        truth.poses.push_back(sim.sensorPose(sim.frameTime(0)).inverse() *
                              sim.sensorPose(sim.frameTime(i)));
    }
    const auto finish_start = std::chrono::steady_clock::now();
    pipeline.map().finish();
    const double finish_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - finish_start).count();

    std::printf("\nodometry over %d simulated %s frames (%s), config %s\n", options.frames,
                options.world.c_str(), options.sensor.c_str(), options.config.c_str());
    std::printf("  %-14s %10s %10s\n", "stage", "median ms", "p95 ms");
    for (const auto& stage : OdometryPipeline::stageNames()) {
        const auto& v = stage_ms[stage];
        std::printf("  %-14s %10.2f %10.2f\n", stage.c_str(), percentile(v, 0.5),
                    percentile(v, 0.95));
    }
    std::printf("  %-14s %10.2f %10.2f\n", "frame", percentile(frame_ms, 0.5),
                percentile(frame_ms, 0.95));
    if (!map_figures.empty()) {
        std::printf("  map update, as the map reports it (median, p95; max for latencies):\n");
        for (const auto& name : map_figures) {
            const auto& v = map_values[name];
            if (endsWith(name, "_scans")) {
                std::printf("    %-22s max %g\n", name.c_str(),
                            *std::max_element(v.begin(), v.end()));
            } else {
                std::printf("    %-22s %10.2f %10.2f\n", name.c_str(), percentile(v, 0.5),
                            percentile(v, 0.95));
            }
        }
    }
    std::printf(
        "  %.2f Hz over the sequence (%.1f s); background map work after the last "
        "frame: %.2f s\n",
        double(options.frames) / wall, wall, finish_s);
    std::printf("  CPU: %.1f ms a frame (all threads)\n", 1e3 * cpu / double(options.frames));
    std::printf("  ICP iterations a frame: median %.0f, p95 %.0f; correspondences: median %.0f\n",
                percentile(iterations, 0.5), percentile(iterations, 0.95), percentile(pairs, 0.5));
    const OdometryErrors e = evaluateOdometry(estimate, truth);
    const double drift =
        (truth.poses.back().inverse() * estimate.poses.back()).translation().norm();
    std::printf(
        "  per-frame error: %.2f cm, %.4f deg (mean); final drift %.3f %% of %.1f m; "
        "ATE %.3f m\n",
        100.0 * e.rpe_t_mean, e.rpe_r_mean, 100.0 * drift / e.path_length, e.path_length,
        e.ate_rmse);
    return 0;
}

}  // namespace lidarmesh::bench
