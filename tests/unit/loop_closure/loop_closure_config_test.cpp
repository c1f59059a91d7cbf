// The loop_closure section: absent, the pipeline resolves as before (no loop_closure key);
// present, every stage defaults and resolves; a misspelt key, type or value is a ConfigError
// naming the key and its line; a rebuild of a surface map is refused when the pipeline is built.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"

using namespace lidarmesh;

namespace {
void build(const std::string& yaml) {
    OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "slam.yaml")));
}
}  // namespace

TEST_CASE("loop_closure: absent it is off, present every stage resolves", "[loop_closure]") {
    OdometryPipeline off(PipelineConfig::fromYaml(ConfigNode::parse("{}")));
    CHECK(off.loopCloser() == nullptr);
    CHECK_FALSE(off.resolvedConfig()["loop_closure"].IsDefined());

    OdometryPipeline on(PipelineConfig::fromYaml(ConfigNode::parse("loop_closure: {}\n")));
    REQUIRE(on.loopCloser() != nullptr);
    const YAML::Node lc = on.resolvedConfig()["loop_closure"];
    CHECK(lc["keyframe_distance"].as<double>() == 2.0);
    CHECK(lc["detector"]["type"].as<std::string>() == "scan_context");
    CHECK(lc["detector"]["sectors"].as<int>() == 60);
    CHECK(lc["verifier"]["type"].as<std::string>() == "icp");
    CHECK(lc["optimizer"]["type"].as<std::string>() == "ceres_pose_graph");
    CHECK(lc["optimizer"]["loop_loss"].as<std::string>() == "cauchy");
    // The resolved config builds the same pipeline again.
    OdometryPipeline again(
        PipelineConfig::fromYaml(ConfigNode(on.resolvedConfig(), "<resolved>", "", 1)));
    CHECK(YAML::Dump(again.resolvedConfig()) == YAML::Dump(on.resolvedConfig()));
}

TEST_CASE("loop_closure: YAML errors name the key and line", "[loop_closure]") {
    REQUIRE_THROWS_WITH(
        build("loop_closure:\n  keyframe_distanc: 2\n"),
        Catch::Contains("slam.yaml:2") && Catch::Contains("loop_closure.keyframe_distanc") &&
            Catch::Contains("valid keys here") && Catch::Contains("keyframe_distance"));
    REQUIRE_THROWS_WITH(build("loop_closure:\n  detector: {type: scan_contxt}\n"),
                        Catch::Contains("slam.yaml:2") &&
                            Catch::Contains("loop_closure.detector.type") &&
                            Catch::Contains("unknown loop_detector type 'scan_contxt'") &&
                            Catch::Contains("scan_context"));
    REQUIRE_THROWS_WITH(build("loop_closure:\n  verifier:\n    min_inlier_ratio: 2\n"),
                        Catch::Contains("slam.yaml:3") &&
                            Catch::Contains("loop_closure.verifier.min_inlier_ratio") &&
                            Catch::Contains("in [0, 1]"));
    REQUIRE_THROWS_WITH(
        build("loop_closure:\n  optimizer: {loop_loss: tukey}\n"),
        Catch::Contains("loop_closure.optimizer.loop_loss") && Catch::Contains("cauchy"));
    REQUIRE_THROWS_WITH(
        build("loop_closure:\n  keyframe_distance: -1\n"),
        Catch::Contains("loop_closure.keyframe_distance") && Catch::Contains("> 0"));
}

TEST_CASE("loop_closure: a rebuild of a surface map and ground-truth poses are refused",
          "[loop_closure]") {
    const std::string tsdf = "registration: {association: {type: ray_cast}}\nmap: {type: tsdf}\n";
    REQUIRE_THROWS_WITH(build(tsdf + "loop_closure: {keyframe_distance: 2.0}\n"),
                        Catch::Contains("loop_closure.rebuild_map") &&
                            Catch::Contains("map 'tsdf'") && Catch::Contains("rebuild_map: false"));
    CHECK_NOTHROW(build(tsdf + "loop_closure: {rebuild_map: false}\n"));
    REQUIRE_THROWS_WITH(build("poses: {source: ground_truth}\nloop_closure: {}\n"),
                        Catch::Contains("poses.source: estimated"));
}

TEST_CASE("loop_closure: every configs/slam file builds, with loop closure on", "[loop_closure]") {
    const std::filesystem::path slam = std::filesystem::path(LIDARMESH_SOURCE_DIR) / "configs/slam";
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(slam)) {
        if (entry.path().extension() != ".yaml") continue;
        INFO(entry.path().string());
        const OdometryPipeline pipeline(PipelineConfig::load(entry.path().string()));
        REQUIRE(pipeline.loopCloser() != nullptr);
        const std::string map = pipeline.resolvedConfig()["map"]["type"].as<std::string>();
        CHECK(pipeline.loopCloser()->config().rebuild_map == (map == "points"));
        ++files;
    }
    CHECK(files == 3);  // frame_to_map, realtime, puma
}
