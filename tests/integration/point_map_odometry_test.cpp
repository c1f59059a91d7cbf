// configs/frame_to_map.yaml, the point-map odometry, on a short simulated city drive: it tracks
// every frame within millimetres, its poses do not depend on the number of threads (the
// range-image normals, the voxel-hash search and the normal equations are split and joined in
// a fixed order), and the voxel-hash search finds the same pairs as the exact kd-tree search
// when the gate is within one map voxel (so the two give the same poses).

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "pipelines/odometry/odometry_pipeline.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {

const std::string kConfig = std::string(LIDARMESH_SOURCE_DIR) + "/configs/frame_to_map.yaml";

sim::SimulationConfig cityConfig() {
    sim::SimulationConfig c;
    c.frames = 12;
    c.seed = 1;
    c.ground_truth.enabled = false;
    return c;
}

const sim::Simulator& city() {
    static const sim::Simulator sim(cityConfig());
    return sim;
}

std::vector<SE3> run(const PipelineConfig& config, int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    OdometryPipeline pipeline(config);
    std::vector<SE3> poses;
    for (std::size_t i = 0; i < city().numFrames(); ++i) {
        poses.push_back(pipeline.processFrame(city().frame(i).scan).pose);
    }
    return poses;
}

bool identical(const SE3& a, const SE3& b) {
    return a.rotation() == b.rotation() && a.translation() == b.translation();
}

}  // namespace

TEST_CASE("frame_to_map.yaml tracks within millimetres, the same with 1 and 2 threads",
          "[pipeline][point_map]") {
    const PipelineConfig config = PipelineConfig::load(kConfig);
    const std::vector<SE3> one = run(config, 1);
    const std::vector<SE3> two = run(config, 2);
    REQUIRE(one.size() == two.size());
    const SE3 first = city().sensorPose(city().frameTime(0));
    std::vector<SE3> truth;
    for (std::size_t i = 0; i < one.size(); ++i) {
        truth.push_back(first.inverse() * city().sensorPose(city().frameTime(i)));
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        INFO("frame " << i);
        CHECK(identical(one[i], two[i]));
        if (i == 0) continue;
        const SE3 error =
            (truth[i - 1].inverse() * truth[i]).inverse() * (two[i - 1].inverse() * two[i]);
        worst = std::max(worst, error.translation().norm());
    }
    // Frame to frame (the second frame has no motion to predict from). Measured: 10.8 mm at
    // the second frame, at most 4.3 mm after it.
    CHECK(worst < 0.015);
    CHECK((truth.back().inverse() * two.back()).translation().norm() < 0.03);
}

TEST_CASE("voxel_hash and the kd-tree search give the same poses with a gate of one voxel",
          "[pipeline][point_map]") {
    // The map's voxels are 0.5 m: every map point within 0.5 m of a query lies in its 27
    // voxels, so both searches return the nearest point within the gate.
    auto with = [](const std::string& association) {
        PipelineConfig c = PipelineConfig::load(kConfig);
        c.association = ConfigNode::parse("{type: " + association + ", max_distance: 0.5}");
        return c;
    };
    const std::vector<SE3> voxel = run(with("voxel_hash"), 2);
    const std::vector<SE3> kdtree = run(with("point_map"), 2);
    for (std::size_t i = 0; i < voxel.size(); ++i) {
        INFO("frame " << i);
        // Equal up to the order in which equidistant points are met and float storage.
        const SE3 d = voxel[i].inverse() * kdtree[i];
        CHECK(d.translation().norm() < 1e-5);
        CHECK(d.angle() < 1e-6);
    }
}

TEST_CASE("frame_to_map.yaml with the adaptive gate tracks and narrows its gate",
          "[pipeline][point_map][gate]") {
    PipelineConfig config = PipelineConfig::load(kConfig);
    config.gate.adaptive = true;
    OdometryPipeline pipeline(config);
    CHECK(pipeline.resolvedConfig()["registration"]["gate"]["adaptive"].as<bool>());
    std::vector<double> gates;
    for (std::size_t i = 0; i < city().numFrames(); ++i) {
        const FrameResult r = pipeline.processFrame(city().frame(i).scan);
        if (r.status == TrackStatus::Tracked) gates.push_back(r.gate);
        const SE3 truth = city().sensorPose(city().frameTime(0)).inverse() *
                          city().sensorPose(city().frameTime(i));
        CHECK((r.pose.translation() - truth.translation()).norm() < 0.02);
    }
    REQUIRE(gates.size() >= 8);
    CHECK(gates.front() == config.gate.initial);  // nothing measured before the first scan
    // Then 3 RMS deviations of the constant-velocity model: the first prediction (no motion
    // yet) is a metre off, the later ones centimetres, so the gate shrinks scan by scan
    // (measured: 2.98 m after the first, 1.20 m after the eleventh).
    for (std::size_t i = 2; i < gates.size(); ++i) CHECK(gates[i] < gates[i - 1]);
    CHECK(gates.back() < 1.5);
}
