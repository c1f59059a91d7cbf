// The README's worked example: a pipeline YAML naming the Welsch kernel (added as one file
// plus one registry line) builds and tracks a known motion.

#include <catch2/catch.hpp>

#include <random>

#include "pipelines/odometry_pipeline.hpp"

using namespace lidarmesh;

namespace {
// A closed box room seen from its inside, with a pillar, as one unorganised scan.
Scan roomScan(const SE3& sensor_pose, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-10.0, 10.0), h(0.0, 4.0), p(0.0, 1.0);
    std::vector<Eigen::Vector3d> world;
    for (int i = 0; i < 4000; ++i) {
        world.emplace_back(u(rng), u(rng), 0.0);
        world.emplace_back(10.0, u(rng), h(rng));
        world.emplace_back(-10.0, u(rng), h(rng));
        world.emplace_back(u(rng), 10.0, h(rng));
        world.emplace_back(u(rng), -10.0, h(rng));
        world.emplace_back(3.0 + p(rng), 2.0, 4.0 * p(rng));
        world.emplace_back(3.0, 2.0 + p(rng), 4.0 * p(rng));
    }
    Scan scan;
    const SE3 inv = sensor_pose.inverse();
    for (const auto& w : world) scan.points.push_back(inv * w);
    return scan;
}
}  // namespace

TEST_CASE("README worked example: a pipeline with the welsch kernel", "[integration][example]") {
    const std::string yaml = R"(
normals: {type: pca, k: 10, radius: 1.0}
registration:
  kernel: {type: welsch, scale: 0.3}
map: {type: points, voxel_size: 0.25}
tracking: {min_correspondences: 500}
)";
    OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "example.yaml")));
    CHECK(pipeline.resolvedConfig()["registration"]["kernel"]["type"].as<std::string>() ==
          "welsch");
    CHECK(pipeline.resolvedConfig()["registration"]["kernel"]["scale"].as<double>() == 0.3);

    std::mt19937 rng(1);
    Vector6d step;
    step << 0.4, 0.05, 0.0, 0.0, 0.0, 0.02;  // 0.4 m forward, a gentle turn
    SE3 truth;
    for (int frame = 0; frame < 4; ++frame) {
        const FrameResult r = pipeline.processFrame(roomScan(truth, rng));
        const SE3 err = truth.inverse() * r.pose;
        INFO("frame " << frame << " status " << toString(r.status));
        CHECK(err.translation().norm() < 0.01);
        CHECK(err.angle() < 0.001);
        truth = truth * SE3::exp(step);
    }
}
