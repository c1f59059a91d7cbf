// configs/slam/frame_to_map.yaml end to end on a small simulated city (36 m blocks, a 432 m
// loop, a 32-beam LiDAR at 5 Hz): 380 frames, once around and 100 m past the start. The loop
// is found and closed: every accepted loop joins keyframes that are within 5 m by the ground
// truth (no false loop), and the optimised poses are nearer the ground truth than the online
// odometry. Measured at the commit that added it (2 loaded cores, about 10 s of CPU): ATE 0.090
// m online, 0.014 m optimised; 30 loops accepted, all true; recall 62.5 %.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "eval/doubled_surface.hpp"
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

// configs/slam/realtime.yaml on the same small loop, with a drift in pitch injected (scan i
// turned by i x 4e-6 rad about the sensor's y axis (pitch), 0.09 deg at the end: the odometry follows
// the turned scans, so its poses climb about 0.3 m by the return, as a real drift would). The
// TSDF block mesh at the online poses (the odometry alone: rebuild_map is false, so the online
// map is realtime.yaml's) meshes the start a second time beside its evicted first pass;
// re-fused from the keyframes at their optimised poses (rebuild_mesh), it is one surface.
// Doubled surface as `lidarmesh evaluate map` measures it; final tiles not decimated, to keep
// the test short.
// Hidden ([.]): as it stands its premise fails - measured at 31f4d9e the online mesh doubles
// only 0.008 % of its 17,889 m^2 (the re-fused one 0.0008 %), so the injected drift does not
// yet double the start; it needs a drift that does (or a loop whose first pass is evicted
// earlier) before it can join the suite. About 50 s of CPU.
TEST_CASE("slam/realtime.yaml re-fuses its mesh at the optimised poses without doubled surface",
          "[.][loop_closure_mesh]") {
    const sim::Simulator city(smallLoop());
    const std::filesystem::path yaml =
        std::filesystem::temp_directory_path() / "lidarmesh_test_slam_realtime.yaml";
    {
        std::ofstream out(yaml);
        out << "base: " << LIDARMESH_SOURCE_DIR << "/configs/slam/realtime.yaml\n"
            << "normals: {type: range_image, width: 1000, height: 32}\n"
            << "map: {global_mesh: {max_error: 0.0}}\n";
    }
    const PipelineConfig config = PipelineConfig::load(yaml.string());
    std::filesystem::remove(yaml);
    OdometryPipeline pipeline(config);
    for (std::size_t i = 0; i < city.numFrames(); ++i) {
        Scan scan = city.frame(i).scan;
        const Eigen::Matrix3d tilt =
            Eigen::AngleAxisd(4e-6 * static_cast<double>(i), Eigen::Vector3d::UnitY())
                .toRotationMatrix();
        for (auto& p : scan.points) p = tilt * p;
        for (auto& n : scan.normals) n = tilt * n;
        pipeline.processFrame(scan);
    }
    // The online map's mesh: every evicted tile and the blocks still in the TSDF.
    const TriangleMesh online = *pipeline.map().mesh();
    pipeline.finishLoopClosure();
    REQUIRE(pipeline.loopCloser()->times().optimizations > 0);
    REQUIRE(pipeline.meshRebuildKeyframes() == pipeline.loopCloser()->keyframes().size());
    pipeline.map().finish();
    const TriangleMesh rebuilt = *pipeline.map().mesh();

    MapMetricsConfig metrics;
    const DoubledSurface before = evaluateDoubledSurface(online, metrics);
    const DoubledSurface after = evaluateDoubledSurface(rebuilt, metrics);
    INFO("doubled surface online " << before.percent << " % of " << before.mesh_area
                                   << " m2, re-fused " << after.percent << " % of "
                                   << after.mesh_area << " m2; re-fusion "
                                   << pipeline.meshRebuildSeconds() << " s");
    CHECK(before.percent > 2.0);
    CHECK(after.percent < 0.5);
    CHECK(after.percent < 0.2 * before.percent);
}
