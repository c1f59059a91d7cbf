// configs/slam/frame_to_map.yaml end to end on a small simulated city (36 m blocks, a 432 m
// loop, a 32-beam LiDAR at 5 Hz): 380 frames, once around and 100 m past the start. The loop
// is found and closed: every accepted loop joins keyframes that are within 5 m by the ground
// truth (no false loop), and the optimised poses are nearer the ground truth than the online
// odometry. Measured at the commit that added it (2 loaded cores, about 10 s of CPU): ATE 0.090
// m online, 0.014 m optimised; 30 loops accepted, all true; recall 62.5 %.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "eval/odometry_metrics.hpp"
#include "loop_closure/loop_evaluation.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {

sim::SimulationConfig smallLoop() {
    sim::SimulationConfig c;
    c.frames = 380;
    c.seed = 1;
    c.sensor = "lidar";
    c.city.block_length = 36.0;
    c.city.block_depth = 36.0;
    c.city.building_depth = 6.0;
    c.city.sidewalk_width = 2.0;
    c.city.street_width = 10.0;
    c.lidar.beams = 32;
    c.lidar.azimuth_steps = 1000;
    c.lidar.rate = 5.0;
    c.ground_truth.enabled = false;
    return c;
}

}  // namespace

TEST_CASE("slam/frame_to_map.yaml closes a small simulated loop without a false loop",
          "[loop_closure][pipeline]") {
    const sim::Simulator city(smallLoop());
    PipelineConfig config =
        PipelineConfig::load(std::string(LIDARMESH_SOURCE_DIR) + "/configs/slam/frame_to_map.yaml");
    config.normals = ConfigNode::parse("{type: range_image, width: 1000, height: 32}");
    OdometryPipeline pipeline(config);
    Trajectory online, truth;
    const SE3 first_inv = city.sensorPose(city.frameTime(0)).inverse();
    for (std::size_t i = 0; i < city.numFrames(); ++i) {
        online.poses.push_back(pipeline.processFrame(city.frame(i).scan).pose);
        truth.poses.push_back(first_inv * city.sensorPose(city.frameTime(i)));
    }
    pipeline.finishLoopClosure();
    const LoopCloser& closer = *pipeline.loopCloser();
    Trajectory optimized;
    optimized.poses = closer.optimizedPoses();
    REQUIRE(optimized.poses.size() == online.poses.size());

    const LoopEvaluation loops = evaluateLoops(closer, truth.poses);
    const double ate_online = evaluateOdometry(online, truth).ate_rmse;
    const double ate_optimized = evaluateOdometry(optimized, truth).ate_rmse;
    INFO("ATE online " << ate_online << " m, optimised " << ate_optimized << " m; "
                       << loops.accepted << " loops accepted, " << loops.accepted_true
                       << " true; recall " << loops.recall);
    CHECK(loops.accepted >= 5);
    CHECK(loops.accepted_true == loops.accepted);  // precision 100 %
    CHECK(loops.recall >= 0.4);
    CHECK(loops.max_translation_error < 0.05);
    CHECK(ate_optimized < 0.04);
    CHECK(ate_optimized < 0.5 * ate_online);
}
