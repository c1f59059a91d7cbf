// The bootstrap's target: frame-to-frame ICP (PUMA's bootstrap) lets the rotation error grow
// scan by scan; registering against a voxel map of the recent scans holds it. The error at the
// end of the bootstrap stays in every pose after it (the local mesh is built at those poses),
// so it bounds the accuracy of the global map with the pipeline's own poses.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "pipelines/odometry/odometry_pipeline.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {

// Rotation error (degrees) of the last of `frames` poses, every frame in the bootstrap.
double finalRotationError(const std::string& bootstrap_map, std::size_t frames) {
    sim::SimulationConfig c;
    c.frames = static_cast<int>(frames);
    c.seed = 1;
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);
    const std::string yaml = "preprocess: {voxel: 0.25}\n"
                             "bootstrap: {scans: 1000, map: " + bootstrap_map + "}\n";
    OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "test.yaml")));
    SE3 pose;
    for (std::size_t i = 0; i < frames; ++i) pose = pipeline.processFrame(sim.frame(i).scan).pose;
    const SE3 first = sim.sensorPose(sim.frameTime(0));
    const SE3 truth = first.inverse() * sim.sensorPose(sim.frameTime(frames - 1));
    const Eigen::AngleAxisd error((truth.rotation().transpose() * pose.rotation()).eval());
    return std::abs(error.angle()) * 180.0 / M_PI;
}

}  // namespace

TEST_CASE("bootstrap against a map of the recent scans drifts less than frame to frame",
          "[pipeline][bootstrap]") {
    const double frame_to_frame = finalRotationError("{type: last_scan}", 15);
    const double frame_to_map =
        finalRotationError("{type: points, voxel_size: 0.5, max_range: 100.0}", 15);
    INFO("rotation error after 15 frames: frame-to-frame " << frame_to_frame
                                                           << " deg, frame-to-map "
                                                           << frame_to_map << " deg");
    CHECK(frame_to_map * 5.0 < frame_to_frame);
    CHECK(frame_to_map < 0.05);
}
