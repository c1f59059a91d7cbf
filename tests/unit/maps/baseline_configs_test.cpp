// The baselines of PUMA's comparisons: configs/baselines/*.yaml build a pipeline and differ
// from configs/puma.yaml in stages only; each baseline map (points, tsdf, surfel), built
// through the registry from YAML, runs as `lidarmesh run` on a simulated city sequence and
// writes its memory series (memory.csv: one row per frame, the map's memoryBytes()).

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <catch2/catch.hpp>

#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pipelines/odometry/run_sequence.hpp"
#include "sim/simulate_sequence.hpp"
#include "support/test_data.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;

namespace {

const std::filesystem::path kBaselines =
    std::filesystem::path(LIDARMESH_SOURCE_DIR) / "configs" / "baselines";

YAML::Node resolve(const std::filesystem::path& file) {
    return OdometryPipeline(PipelineConfig::load(file.string())).resolvedConfig();
}

}  // namespace

TEST_CASE("baselines: the shipped configurations build and change only PUMA's stages",
          "[maps][baselines]") {
    // file -> (association, metric, map) it must select.
    const std::map<std::string, std::vector<std::string>> expected{
        {"icp_frame_to_frame.yaml", {"point_map", "point_to_plane", "last_scan"}},
        {"icp_frame_to_map.yaml", {"point_map", "point_to_plane", "points"}},
        {"icp_frame_to_map_p2p.yaml", {"point_map", "point_to_point", "points"}},
        {"icp_frame_to_mesh_nn.yaml", {"nearest_neighbor", "point_to_plane", "mesh"}},
        {"tsdf.yaml", {"ray_cast", "point_to_plane", "tsdf"}},
        {"surfel.yaml", {"point_map", "point_to_plane", "surfel"}},
    };
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kBaselines)) {
        if (entry.path().extension() == ".yaml") ++files;
    }
    CHECK(files == expected.size());
    const YAML::Node puma = resolve(kBaselines.parent_path() / "puma.yaml");
    for (const auto& [name, stages] : expected) {
        INFO(name);
        const YAML::Node r = resolve(kBaselines / name);
        CHECK(r["registration"]["association"]["type"].as<std::string>() == stages[0]);
        CHECK(r["registration"]["metric"]["type"].as<std::string>() == stages[1]);
        CHECK(r["map"]["type"].as<std::string>() == stages[2]);
        // Everything that is not a stage choice is PUMA's, except that the baselines map
        // every point: PUMA's reference replaces the scan by its range image's vertex map
        // (about half the points), which no baseline of its Table I does.
        CHECK(r["normals"]["vertex_map"].as<std::string>() == "none");
        YAML::Node normals = YAML::Clone(r["normals"]);
        normals["vertex_map"] = puma["normals"]["vertex_map"];
        CHECK(YAML::Dump(normals) == YAML::Dump(puma["normals"]));
        for (const char* section : {"preprocess", "tracking"}) {
            INFO(section);
            CHECK(YAML::Dump(r[section]) == YAML::Dump(puma[section]));
        }
        for (const char* part : {"kernel", "solver"}) {
            INFO(part);
            CHECK(YAML::Dump(r["registration"][part]) == YAML::Dump(puma["registration"][part]));
        }
        CHECK(r["registration"]["association"]["max_distance"].as<double>() ==
              puma["registration"]["association"]["max_distance"].as<double>());
    }
}

TEST_CASE("baselines: each map runs in the pipeline and writes its memory series",
          "[maps][baselines][tsdf][surfel]") {
    sim::SimulationConfig c = sim_test::quickCity(6);
    c.lidar.azimuth_steps = 1000;
    c.ground_truth.enabled = false;
    const auto data = test::scratchDir("baseline_maps_data");
    sim::simulateSequence(c, data.string());
    const std::string common =
        "preprocess: {voxel: 0.5}\nbootstrap: {scans: 0}\nregistration:\n  association: ";
    // map type -> (its YAML, the file the run writes it to)
    const std::map<std::string, std::pair<std::string, std::string>> maps{
        {"points", {common + "{type: point_map}\nmap: {type: points}\n", "map.ply"}},
        {"tsdf", {common + "{type: ray_cast}\nmap: {type: tsdf}\n", "mesh.ply"}},
        {"surfel", {common + "{type: point_map}\nmap: {type: surfel}\n", "map.ply"}},
    };
    for (const auto& [type, spec] : maps) {
        INFO(type);
        const auto dir = test::scratchDir("baseline_maps_" + type);
        RunOptions options;
        options.config_file = (dir / "config.yaml").string();
        std::ofstream(options.config_file) << spec.first;
        options.data = data.string();
        options.sequence = "00";
        options.out_dir = (dir / "run").string();
        options.progress = false;
        const RunSummary summary = runSequence(options);
        REQUIRE(summary.frames == 6u);
        CHECK(summary.lost_frames == 0u);
        // The odometry on the map's target follows the ground truth.
        REQUIRE(summary.errors);
        CHECK(summary.errors->ate_rmse < 0.05);
        CHECK(std::filesystem::exists(dir / "run" / spec.second));
        // memory.csv: frame, map_bytes, the map's parts (which add up to it), process_rss.
        std::ifstream csv(dir / "run" / "memory.csv");
        std::string line;
        std::getline(csv, line);
        CHECK(line.rfind("frame,map_bytes", 0) == 0);
        CHECK(line.size() > 12);
        CHECK(line.substr(line.size() - 12) == ",process_rss");
        std::vector<double> bytes;
        while (std::getline(csv, line)) {
            std::stringstream row(line);
            std::string cell;
            std::vector<double> v;
            while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
            REQUIRE(v.size() >= 2);
            CHECK(v[0] == double(bytes.size()));
            CHECK(v[1] > 0.0);
            REQUIRE(v.size() >= 3);
            CHECK(v.back() > v[1]);  // the process holds at least its map
            if (v.size() > 3) {
                double parts = 0.0;
                for (std::size_t k = 2; k + 1 < v.size(); ++k) parts += v[k];
                CHECK(parts == v[1]);
            }
            bytes.push_back(v[1]);
        }
        CHECK(bytes.size() == 6u);
        // The map grows as the vehicle drives into new streets.
        CHECK(bytes.back() > bytes.front());
    }
}
