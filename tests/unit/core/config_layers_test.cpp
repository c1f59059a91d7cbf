// A configuration file that changes a few keys of a base file: the merge rules, and the
// shipped ablations, each differing from configs/puma.yaml in exactly its own keys.

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <catch2/catch.hpp>

#include "core/config_layers.hpp"
#include "core/error.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;

namespace {
void write(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file) << text;
}
const auto noCheck = [](const ConfigNode&) {};
}  // namespace

TEST_CASE("overlay merges maps and replaces a stage whose type changes", "[config][layers]") {
    const YAML::Node base = YAML::Load(
        "a: {type: ray_cast, max_distance: 1.0, range_margin: 1.5}\n"
        "b: {type: huber, scale: 0.5}\nc: [1, 2]\nd: 4\n");
    const YAML::Node merged =
        overlay(base, YAML::Load("a: {type: point_map}\nb: {scale: 0.2}\nc: [3]\ne: 5\n"));
    CHECK(merged["a"]["type"].as<std::string>() == "point_map");
    CHECK_FALSE(merged["a"]["range_margin"]);  // belonged to ray_cast
    CHECK(merged["b"]["type"].as<std::string>() == "huber");
    CHECK(merged["b"]["scale"].as<double>() == 0.2);
    CHECK(merged["c"].size() == 1);
    CHECK(merged["d"].as<int>() == 4);
    CHECK(merged["e"].as<int>() == 5);
    CHECK(base["b"]["scale"].as<double>() == 0.5);  // the base is unchanged
}

TEST_CASE("base files resolve relative to the file, and bad bases are named", "[config][layers]") {
    const auto dir = test::scratchDir("config_layers");
    std::filesystem::create_directories(dir / "sub");
    write(dir / "base.yaml", "preprocess: {voxel: 0.5}\nmap: {type: points, voxel_size: 1.0}\n");
    write(dir / "sub" / "child.yaml", "base: ../base.yaml\npreprocess: {min_range: 1.0}\n");
    const PipelineConfig c = PipelineConfig::load((dir / "sub" / "child.yaml").string());
    CHECK(c.preprocess.voxel == 0.5);
    CHECK(c.preprocess.min_range == 1.0);
    CHECK(c.map["voxel_size"].yaml().as<double>() == 1.0);

    write(dir / "missing.yaml", "base: nowhere.yaml\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "missing.yaml").string(), noCheck),
                        Catch::Contains("missing.yaml:1") && Catch::Contains("does not exist"));
    write(dir / "loop_a.yaml", "base: loop_b.yaml\n");
    write(dir / "loop_b.yaml", "base: loop_a.yaml\n");
    REQUIRE_THROWS_AS(loadLayered((dir / "loop_a.yaml").string(), noCheck), ConfigError);
    // An error in the base names the base.
    write(dir / "bad_base.yaml", "preprocess: {voxels: 0.5}\n");
    write(dir / "child2.yaml", "base: bad_base.yaml\n");
    REQUIRE_THROWS_WITH(PipelineConfig::load((dir / "child2.yaml").string()),
                        Catch::Contains("bad_base.yaml:1") && Catch::Contains("preprocess.voxels"));
}

namespace {
// The dotted paths of the leaves in which two resolved configurations differ; a stage whose
// type changed counts as one leaf (its other keys belong to the type).
void differingPaths(const YAML::Node& a, const YAML::Node& b, const std::string& path,
                    std::set<std::string>& out) {
    if (a.IsMap() && b.IsMap() && YAML::Dump(a["type"]) == YAML::Dump(b["type"])) {
        std::set<std::string> keys;
        for (const auto& kv : a) keys.insert(kv.first.as<std::string>());
        for (const auto& kv : b) keys.insert(kv.first.as<std::string>());
        for (const auto& key : keys) {
            differingPaths(a[key], b[key], path.empty() ? key : path + "." + key, out);
        }
    } else if (YAML::Dump(a) != YAML::Dump(b)) {
        out.insert(path);
    }
}
}  // namespace

TEST_CASE(
    "each ablation differs from puma.yaml in its own keys only, and the reference "
    "undoes every departure",
    "[config][layers][ablations]") {
    const std::string dir = std::string(LIDARMESH_SOURCE_DIR) + "/configs/";
    const YAML::Node puma =
        OdometryPipeline(PipelineConfig::load(dir + "puma.yaml")).resolvedConfig();
    const std::set<std::string> vertex_map{"normals.vertex_map"};
    const std::set<std::string> bootstrap{"bootstrap.map"};
    // Open3D's Poisson on one thread (bit-reproducible), puma.yaml's pcl on all cores.
    const std::set<std::string> mesher{"map.mesher.backend", "map.mesher.density",
                                       "map.mesher.threads"};
    const std::set<std::string> voxel{"map.voxel"};
    const std::set<std::string> trim{"map.mesher.max_distance"};
    const std::set<std::string> merge{"map.fuser.merge"};
    const std::set<std::string> cycle{"registration.solver.stop_on_cycle"};
    std::set<std::string> reference;
    for (const auto* part : {&vertex_map, &bootstrap, &mesher, &voxel, &trim, &merge, &cycle}) {
        reference.insert(part->begin(), part->end());
    }
    // Point-to-point also changes the association: ray casting cannot drive it.
    const std::map<std::string, std::set<std::string>> ablations{
        {"association_nearest_neighbor.yaml", {"registration.association"}},
        {"association_mesh_sample.yaml", {"registration.association"}},
        {"metric_point_to_point.yaml", {"registration.metric", "registration.association"}},
        {"metric_plane_to_plane.yaml", {"registration.metric"}},
        {"kernel_none.yaml", {"registration.kernel"}},
        {"mesh_vertex_map.yaml", vertex_map},
        {"register_all_points.yaml", vertex_map},
        {"bootstrap_frame_to_frame.yaml", bootstrap},
        {"mesh_open3d.yaml", mesher},
        {"mesh_open3d_support.yaml", {"map.mesher.backend", "map.mesher.threads"}},
        {"mesh_full_window.yaml", voxel},
        {"puma_async.yaml", {"map.async", "map.remesh_every", "map.mesher.threads"}},
        {"solver_no_cycle_stop.yaml", cycle},
        {"puma_reference.yaml", reference}};
    for (const auto& [file, paths] : ablations) {
        INFO(file);
        const YAML::Node a =
            OdometryPipeline(PipelineConfig::load(dir + "ablations/" + file)).resolvedConfig();
        std::set<std::string> differ;
        differingPaths(a, puma, "", differ);
        CHECK(differ == paths);
    }
    // The reference's values.
    const YAML::Node ref =
        OdometryPipeline(PipelineConfig::load(dir + "ablations/puma_reference.yaml"))
            .resolvedConfig();
    CHECK(ref["normals"]["vertex_map"].as<std::string>() == "scan");
    CHECK(ref["bootstrap"]["map"]["type"].as<std::string>() == "last_scan");
    CHECK(ref["map"]["mesher"]["backend"].as<std::string>() == "open3d");
    CHECK(ref["map"]["mesher"]["density"].as<std::string>() == "octree");
    CHECK(ref["map"]["voxel"].as<double>() == 0.0);
    CHECK(ref["map"]["mesher"]["max_distance"].as<double>() == 0.0);
    CHECK(ref["map"]["fuser"]["merge"].as<std::string>() == "none");
    CHECK_FALSE(ref["registration"]["solver"]["stop_on_cycle"].as<bool>());
}

TEST_CASE("a base that is a folder, or YAML whose aliases expand without end, is a ConfigError",
          "[config][layers][fuzz]") {
    const auto dir = test::scratchDir("config_layers_limits");
    write(dir / "folder.yaml", "base: .\nmap: {type: points}\n");
    REQUIRE_THROWS_AS(loadLayered((dir / "folder.yaml").string(), noCheck), ConfigError);
    REQUIRE_THROWS_WITH(loadLayered((dir / "folder.yaml").string(), noCheck),
                        Catch::Contains("not a regular file"));

    // Nine levels of ten aliases each: 10^9 nodes once expanded (overlay clones them).
    std::string text = "base: b.yaml\nx0: &x0 [a, a, a, a, a, a, a, a, a, a]\n";
    for (int i = 1; i < 9; ++i) {
        text += "x" + std::to_string(i) + ": &x" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *x" : "*x") + std::to_string(i - 1);
        text += "]\n";
    }
    write(dir / "laughs.yaml", text);
    write(dir / "b.yaml", "map: {type: points}\n");
    REQUIRE_THROWS_AS(loadLayered((dir / "laughs.yaml").string(), noCheck), ConfigError);
    REQUIRE_THROWS_WITH(
        loadLayered((dir / "laughs.yaml").string(), noCheck),
        Catch::Contains("laughs.yaml: more than 100000 YAML nodes") && Catch::Contains("aliases"));
}

TEST_CASE("a base whose name the file system refuses is a ConfigError naming the key",
          "[config][layers][fuzz]") {
    // Found by fuzz_config_layers: std::filesystem::exists threw filesystem_error (ENAMETOOLONG).
    const auto dir = test::scratchDir("config_layers_long_base");
    write(dir / "a.yaml", "base: " + std::string(300, 'b') + ".yaml\n");
    REQUIRE_THROWS_AS(loadLayered((dir / "a.yaml").string(), noCheck), ConfigError);
    REQUIRE_THROWS_WITH(loadLayered((dir / "a.yaml").string(), noCheck),
                        Catch::Contains("a.yaml:1: key 'base'") &&
                            Catch::Contains("cannot be read: File name too long"));
}

TEST_CASE("bases that form a cycle are a ConfigError naming the cycle",
          "[config][layers][badinput]") {
    const auto dir = test::scratchDir("config_layers_cycle");
    write(dir / "a.yaml", "base: b.yaml\nmap: {voxel_size: 0.5}\n");
    write(dir / "b.yaml", "base: ./a.yaml\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "a.yaml").string(), noCheck),
                        Catch::Contains("b.yaml:1: key 'base'") &&
                            Catch::Contains("cycle (a.yaml -> b.yaml -> a.yaml)"));
    write(dir / "self.yaml", "base: self.yaml\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "self.yaml").string(), noCheck),
                        Catch::Contains("self.yaml:1: key 'base'") &&
                            Catch::Contains("cycle (self.yaml -> self.yaml)"));
}

TEST_CASE("a YAML file that is not UTF-8 is a ConfigError naming the line and byte",
          "[config][layers][badinput]") {
    const auto dir = test::scratchDir("config_not_utf8");
    // Latin-1 "é" (0xE9) in a comment and in a key: yaml-cpp takes either as it is.
    write(dir / "latin1.yaml", "map:\n  voxel_size: 0.5  # caf\xe9\n");
    REQUIRE_THROWS_AS(loadLayered((dir / "latin1.yaml").string(), noCheck), ConfigError);
    REQUIRE_THROWS_WITH(loadLayered((dir / "latin1.yaml").string(), noCheck),
                        Catch::Contains("latin1.yaml:2: byte 0xE9 at column 25 is not UTF-8"));
    write(dir / "utf8.yaml",
          "map:\n  voxel_size: 0.5  # caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x97\n");
    CHECK_NOTHROW(loadLayered((dir / "utf8.yaml").string(), noCheck));
}

TEST_CASE("an empty YAML file is a ConfigError; {} runs with the defaults",
          "[config][layers][badinput]") {
    const auto dir = test::scratchDir("config_empty");
    for (const std::string text : {"", "\n\n", "# only a comment\n  # and another\n", "---\n"}) {
        write(dir / "empty.yaml", text);
        REQUIRE_THROWS_WITH(
            loadLayered((dir / "empty.yaml").string(), noCheck),
            Catch::Contains("empty.yaml: holds no configuration") && Catch::Contains("write {}"));
    }
    write(dir / "defaults.yaml", "# every default\n{}\n");
    CHECK_NOTHROW(loadLayered((dir / "defaults.yaml").string(), noCheck));
    write(dir / "child.yaml", "base: empty.yaml\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "child.yaml").string(), noCheck),
                        Catch::Contains("empty.yaml: holds no configuration"));
}

TEST_CASE("a YAML key over 1024 characters is named as such, not as yaml-cpp's flow error",
          "[config][layers][badinput]") {
    const auto dir = test::scratchDir("config_long_key");
    const std::string key(5000, 'k');
    write(dir / "block.yaml", "map:\n  " + key + ": 1\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "block.yaml").string(), noCheck),
                        Catch::Contains("block.yaml:2: a key of 5000 characters") &&
                            Catch::Contains("at most 1024"));
    write(dir / "flow.yaml", "preprocess: {voxel: 0.5}\nmap: {" + key + ": 1}\n");
    REQUIRE_THROWS_WITH(loadLayered((dir / "flow.yaml").string(), noCheck),
                        Catch::Contains("flow.yaml:2: a key of 5000 characters"));
    // A long value is fine.
    write(dir / "value.yaml", "description: " + std::string(5000, 'v') + "\n");
    CHECK_NOTHROW(loadLayered((dir / "value.yaml").string(), noCheck));
}
