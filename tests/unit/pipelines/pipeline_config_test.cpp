// Building a pipeline checks every stage name, key and type, and that the stages fit together,
// before any data is read.

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"

using namespace lidarmesh;

namespace {
void build(const std::string& yaml) {
    OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "pipe.yaml")));
}
}  // namespace

TEST_CASE("An empty config builds the default pipeline and resolves every default", "[pipeline]") {
    OdometryPipeline p(PipelineConfig::fromYaml(ConfigNode::parse("{}")));
    const YAML::Node& r = p.resolvedConfig();
    CHECK(r["normals"]["type"].as<std::string>() == "range_image");
    CHECK(r["registration"]["metric"]["type"].as<std::string>() == "point_to_plane");
    CHECK(r["registration"]["kernel"]["scale"].as<double>() == 0.5);
    CHECK(r["registration"]["solver"]["max_iterations"].as<int>() == 30);
    CHECK(r["map"]["type"].as<std::string>() == "points");
    // The resolved config builds the same pipeline again.
    OdometryPipeline again(PipelineConfig::fromYaml(ConfigNode(r, "<resolved>", "", 1)));
    CHECK(YAML::Dump(again.resolvedConfig()) == YAML::Dump(r));
}

TEST_CASE("Misspelt stage type, section or key is a ConfigError with the line", "[pipeline]") {
    REQUIRE_THROWS_WITH(build("registration:\n  metric: {type: point_to_plan}\n"),
                        Catch::Contains("pipe.yaml:2") &&
                            Catch::Contains("unknown metric type 'point_to_plan'") &&
                            Catch::Contains("plane_to_plane, point_to_plane, point_to_point"));
    REQUIRE_THROWS_WITH(build("registraton: {}\n"),
                        Catch::Contains("registraton") && Catch::Contains("valid keys here"));
    REQUIRE_THROWS_WITH(build("registration:\n  solver: {max_iterations: many}\n"),
                        Catch::Contains("pipe.yaml:2") && Catch::Contains("integer"));
    REQUIRE_THROWS_WITH(build("preprocess: {max_range: 1.0, min_range: 2.0}\n"),
                        Catch::Contains("max_range") && Catch::Contains("> min_range"));
}

TEST_CASE("Stages that do not fit together are refused at build time", "[pipeline]") {
    REQUIRE_THROWS_WITH(
        build("normals: {type: none}\nregistration:\n  metric: {type: point_to_plane}\n"),
        Catch::Contains("needs target normals") && Catch::Contains("normals.type is 'none'"));
    REQUIRE_THROWS_WITH(
        build("normals: {type: none}\nregistration:\n  metric: {type: plane_to_plane}\n"),
        Catch::Contains("needs"));
    REQUIRE_THROWS_WITH(
        build("registration:\n  association: {type: ray_cast}\nmap: {type: points}\n"),
        Catch::Contains("association 'ray_cast' searches mesh, ray_scene targets") &&
            Catch::Contains("map 'points' provides voxel points"));
    REQUIRE_THROWS_WITH(
        build("registration:\n  association: {type: voxel_hash}\nmap: {type: last_scan}\n"),
        Catch::Contains("association 'voxel_hash' searches voxel points targets") &&
            Catch::Contains("map 'last_scan' provides points"));
    CHECK_NOTHROW(build("registration:\n  association: {type: voxel_hash}\nmap: {type: points}\n"));
    REQUIRE_THROWS_WITH(
        build("bootstrap: {association: {type: nearest_neighbor}}\n"),
        Catch::Contains("bootstrap map 'last_scan'") && Catch::Contains("point_map"));
    CHECK_NOTHROW(
        build("normals: {type: none}\nregistration:\n  metric: {type: point_to_point}\n"));
}

TEST_CASE("bootstrap.map: the previous scan by default, any map of points, nothing else",
          "[pipeline][bootstrap]") {
    OdometryPipeline p(PipelineConfig::fromYaml(ConfigNode::parse("{}")));
    CHECK(p.resolvedConfig()["bootstrap"]["map"]["type"].as<std::string>() == "last_scan");
    OdometryPipeline q(PipelineConfig::fromYaml(
        ConfigNode::parse("bootstrap: {map: {type: points, voxel_size: 0.5, max_range: 60.0}}")));
    CHECK(q.resolvedConfig()["bootstrap"]["map"]["max_range"].as<double>() == 60.0);
    REQUIRE_THROWS_WITH(
        build("bootstrap:\n  map: {type: tsdf}\n"),
        Catch::Contains("pipe.yaml:2") && Catch::Contains("use last_scan or points"));
}
