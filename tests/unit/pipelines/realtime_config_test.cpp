// configs/realtime.yaml: ray-cast ICP on map: tsdf_blocks builds, and registers 12 frames of
// the quick simulated city with every frame tracked on the mesh (no bootstrap, no fallback):
// within 1 cm of the ground-truth motion per frame on average (measured 4.6 mm), 5 cm at
// worst (measured 1.1 cm; the second frame registers on the mesh of one scan), and 3 cm of
// the ground truth at the end (measured 4.9 mm).

#include <catch2/catch.hpp>

#include "pipelines/odometry/odometry_pipeline.hpp"
#include "sim/simulator.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;

TEST_CASE("realtime.yaml registers a simulated drive on its block mesh", "[pipeline][realtime]") {
    const std::string file = std::string(LIDARMESH_SOURCE_DIR) + "/configs/realtime.yaml";
    OdometryPipeline pipeline(PipelineConfig::load(file));
    CHECK(pipeline.resolvedConfig()["map"]["type"].as<std::string>() == "tsdf_blocks");
    CHECK(pipeline.resolvedConfig()["registration"]["association"]["type"].as<std::string>() ==
          "ray_cast");

    sim::SimulationConfig c = sim_test::quickCity(12);
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);
    const SE3 first = sim.sensorPose(sim.frameTime(0));
    sim::Measurement m;
    double worst_step = 0.0, sum_step = 0.0;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        sim.frame(i, m);
        const FrameResult r = pipeline.processFrame(m.scan);
        if (i > 0) CHECK(toString(r.status) == std::string("tracked"));
        if (i == 0) continue;
        const SE3 truth = first.inverse() * sim.sensorPose(sim.frameTime(i));
        const SE3 truth_prev = first.inverse() * sim.sensorPose(sim.frameTime(i - 1));
        const auto& poses = pipeline.poses();
        const SE3 step = poses[i - 1].inverse() * poses[i];
        const SE3 true_step = truth_prev.inverse() * truth;
        const double error = (true_step.inverse() * step).translation().norm();
        worst_step = std::max(worst_step, error);
        sum_step += error;
    }
    const SE3 truth = first.inverse() * sim.sensorPose(sim.frameTime(sim.numFrames() - 1));
    const double final_error = (truth.inverse() * pipeline.poses().back()).translation().norm();
    const double mean_step = sum_step / static_cast<double>(sim.numFrames() - 1);
    INFO("per-frame error mean " << mean_step << " m, worst " << worst_step << " m; final "
                                 << final_error << " m");
    CHECK(mean_step < 0.01);
    CHECK(worst_step < 0.05);
    CHECK(final_error < 0.03);
}
