// The shipped map configurations (configs/puma.yaml, configs/ablations/*.yaml) build a
// pipeline: every key is valid, the stages fit together, and the map is the one the file
// names.

#include <filesystem>

#include <catch2/catch.hpp>

#include "pipelines/odometry/odometry_pipeline.hpp"

using namespace lidarmesh;

TEST_CASE("mesh map: the shipped configurations (puma.yaml, ablations) build",
          "[maps][mesh][ppm]") {
    const std::filesystem::path configs = std::filesystem::path(LIDARMESH_SOURCE_DIR) / "configs";
    std::vector<std::filesystem::path> files{configs / "puma.yaml"};
    for (const auto& entry : std::filesystem::directory_iterator(configs / "ablations")) {
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
    REQUIRE(files.size() >= 6);
    for (const auto& file : files) {
        INFO(file.string());
        const PipelineConfig config = PipelineConfig::load(file.string());
        const OdometryPipeline pipeline(config);
        const YAML::Node map = pipeline.resolvedConfig()["map"];
        CHECK(map["type"].as<std::string>() == config.map["type"].yaml().as<std::string>());
    }
    // puma.yaml is PUMA's parameters.
    const ConfigNode puma = ConfigNode::load((configs / "puma.yaml").string());
    const YAML::Node map = OdometryPipeline(PipelineConfig::fromYaml(puma)).resolvedConfig()["map"];
    CHECK(map["window"].as<int>() == 30);
    CHECK(map["remesh_every"].as<int>() == 1);
    CHECK(map["mesher"]["depth"].as<int>() == 10);
    CHECK(map["pruner"]["quantile"].as<double>() == 0.1);
    CHECK(map["fuser"]["every"].as<int>() == 30);
}
