// The lidarmesh command line as a user meets it: --help everywhere, one clear line and exit
// code 2 for configuration errors (before any data is read), 1 for bad data, and a complete,
// self-describing run folder.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/triangle_mesh.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/trajectory_io.hpp"
#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
using lidarmesh::test::shippedConfig;
namespace fs = std::filesystem;

namespace {
std::size_t countLines(const fs::path& p) {
    std::ifstream in(p);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}
}  // namespace

TEST_CASE("--help works for the tool and every subcommand", "[cli]") {
    for (const std::string cmd :
         {"", "run", "simulate", "evaluate", "bench", "stages", "experiment", "decimate", "view"}) {
        std::string out;
        INFO(cmd);
        CHECK(runCli(cmd + " --help", &out) == 0);
        CHECK_THAT(out, Catch::Contains("Usage"));
    }
    std::string out;
    runCli("run --help", &out);
    CHECK_THAT(out, Catch::Contains("--config") && Catch::Contains("--frames") &&
                        Catch::Contains("Exit codes"));
}

TEST_CASE("A misspelt stage type exits 2 naming the file, line, key and valid types", "[cli]") {
    const auto dir = scratchDir("cli_bad_type");
    const fs::path cfg = dir / "typo.yaml";
    std::ofstream(cfg) << "normals: {type: range_image}\nregistration:\n  kernel: {type: hubber}\n";
    std::string out;
    // --data points at an empty folder: the configuration must fail before it is looked at.
    CHECK(runCli("run --config " + cfg.string() + " --data " + dir.string() + " --out " +
                     (dir / "out").string(),
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("typo.yaml:3") && Catch::Contains("registration.kernel.type") &&
                        Catch::Contains("unknown kernel type 'hubber'") &&
                        Catch::Contains("valid types: cauchy, geman_mcclure, huber"));
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("Usage errors exit 2, data errors exit 1", "[cli]") {
    const auto dir = scratchDir("cli_codes");
    std::string out;
    CHECK(runCli("run --config " + shippedConfig("frame_to_map.yaml"), &out) == 2);  // no --data
    CHECK(runCli("frobnicate", &out) == 2);
    CHECK(runCli("run --config " + shippedConfig("frame_to_map.yaml") + " --data " + dir.string() +
                     " --frames 5:2",
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("--frames"));
    // A folder with one truncated scan: a data error naming the file.
    std::ofstream(dir / "000000.bin", std::ios::binary) << std::string(17, '\0');
    CHECK(runCli("run --config " + shippedConfig("frame_to_map.yaml") + " --data " + dir.string() +
                     " --out " + (dir / "out").string(),
                 &out) == 1);
    CHECK_THAT(out, Catch::Contains("000000.bin") && Catch::Contains("multiple of 16"));
    CHECK(!fs::exists(dir / "out" / "poses.txt"));
}

TEST_CASE("run writes a complete, self-describing run folder", "[cli][sim]") {
    const auto dir = scratchDir("cli_run");
    std::string out;
    REQUIRE(runCli("simulate --world city --frames 6 --seed 2 --no-ground-truth --out " +
                       (dir / "data").string(),
                   &out) == 0);
    const fs::path res = dir / "res";
    REQUIRE(runCli("run --config " + shippedConfig("frame_to_map.yaml") + " --data " +
                       (dir / "data").string() + " --sequence 00 --frames 1:6 --out " +
                       res.string(),
                   &out) == 0);
    INFO(out);
    CHECK_THAT(out, Catch::Contains("5 frames") && Catch::Contains("ATE"));
    for (const char* f : {"poses.txt", "config.yaml", "timings.csv", "memory.csv", "run.json",
                          "ground_truth.txt", "map.ply"}) {
        CHECK(fs::exists(res / f));
    }
    CHECK(countLines(res / "poses.txt") == 5);
    CHECK(countLines(res / "timings.csv") == 6);  // header + frames
    for (const auto& e : fs::directory_iterator(res)) CHECK(e.path().extension() != ".partial");
    std::ifstream in(res / "run.json");
    const nlohmann::json run = nlohmann::json::parse(in);
    CHECK(run["num_frames"] == 5);
    CHECK(run["revision"].get<std::string>().size() >= 7);
    CHECK(run["metrics"]["rpe_t_mean_m"].get<double>() < 0.05);
    // The resolved configuration runs again as it is.
    REQUIRE(runCli("run --config " + (res / "config.yaml").string() + " --data " +
                       (dir / "data").string() + " --sequence 00 --frames 1:3 --out " +
                       (dir / "again").string(),
                   &out) == 0);
}

TEST_CASE("stages lists every kind and rejects an unknown one", "[cli]") {
    std::string out;
    CHECK(runCli("stages", &out) == 0);
    CHECK_THAT(out, Catch::Contains("ray_cast") && Catch::Contains("tukey") &&
                        Catch::Contains("density_quantile") && Catch::Contains("max_distance"));
    CHECK(runCli("stages kernels", &out) == 2);
    CHECK_THAT(out, Catch::Contains("valid: normals, association"));
}

TEST_CASE("evaluate odometry: KITTI errors per sequence and pooled, as a table and JSON",
          "[cli][eval]") {
    const auto dir = scratchDir("cli_eval_odometry");
    // 200 m straight at 1 m a frame; the estimate drives 1.01 m a frame. Only 100 m segments
    // fit, each spanning 101 m of ground truth: t_err = 1.01 %.
    lidarmesh::Trajectory gt, est;
    for (int i = 0; i <= 200; ++i) {
        gt.poses.emplace_back(Eigen::Matrix3d::Identity(), Eigen::Vector3d(i, 0, 0));
        est.poses.emplace_back(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1.01 * i, 0, 0));
    }
    const std::string g = (dir / "gt.txt").string(), e = (dir / "est.txt").string();
    lidarmesh::writeKittiPoses(g, gt);
    lidarmesh::writeKittiPoses(e, est);
    std::string out;
    REQUIRE(runCli("evaluate odometry --est " + e + " --gt " + g + " --json " +
                       (dir / "one.json").string(),
                   &out) == 0);
    INFO(out);
    CHECK_THAT(out, Catch::Contains("1.010") && Catch::Contains("length m"));
    nlohmann::json one = nlohmann::json::parse(std::ifstream(dir / "one.json"));
    CHECK(one["kitti_t_err_percent"].get<double>() == Approx(1.01).epsilon(1e-9));
    CHECK(one["kitti_segments"] == 10);
    CHECK(one["kitti_per_length"][0]["length_m"] == 100.0);
    // --poses is the former name of --est; two sequences pool their segments.
    REQUIRE(runCli("evaluate odometry --poses " + e + " " + g + " --gt " + g + " " + g +
                       " --json " + (dir / "two.json").string(),
                   &out) == 0);
    nlohmann::json two = nlohmann::json::parse(std::ifstream(dir / "two.json"));
    CHECK(two["kitti"]["t_err_percent"].get<double>() == Approx(0.505).epsilon(1e-9));
    CHECK(two["kitti"]["segments"] == 20);
    CHECK(two["sequences"].size() == 2);
    CHECK(runCli("evaluate odometry --est " + e + " " + g + " --gt " + g, &out) == 2);
    CHECK_THAT(out, Catch::Contains("one ground truth per estimate"));
    CHECK(runCli("evaluate", &out) == 2);
}

TEST_CASE("evaluate map: a mesh or a cloud against a ground-truth cloud", "[cli][eval]") {
    const auto dir = scratchDir("cli_eval_map");
    // Ground truth: a 1 m square of points 1 cm apart; the model: the same 5 cm above it.
    std::vector<Eigen::Vector3d> gt, model;
    for (int i = 0; i < 100; ++i) {
        for (int j = 0; j < 100; ++j) {
            gt.emplace_back(0.01 * i, 0.01 * j, 0.0);
            model.emplace_back(0.01 * i, 0.01 * j, 0.05);
        }
    }
    const std::string g = (dir / "gt.ply").string(), c = (dir / "model.ply").string();
    lidarmesh::writePointCloudPly(g, gt);
    lidarmesh::writePointCloudPly(c, model);
    lidarmesh::TriangleMesh square;
    square.vertices = {{0, 0, 0.05}, {0.99, 0, 0.05}, {0.99, 0.99, 0.05}, {0, 0.99, 0.05}};
    square.triangles = {{0, 1, 2}, {0, 2, 3}};
    const std::string m = (dir / "mesh.ply").string();
    lidarmesh::writePly(m, square);

    std::string out;
    REQUIRE(runCli("evaluate map --gt " + g + " --cloud " + c + " --json " +
                       (dir / "cloud.json").string(),
                   &out) == 0);
    INFO(out);
    CHECK_THAT(out, Catch::Contains("accuracy") && Catch::Contains("F-score"));
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "cloud.json"));
    CHECK(j["accuracy_m"].get<double>() == Approx(0.05).epsilon(1e-6));
    CHECK(j["completeness_m"].get<double>() == Approx(0.05).epsilon(1e-6));
    CHECK(j["fscore_percent"].get<double>() == Approx(100.0));
    CHECK(j["far_percent"].get<double>() == Approx(100.0));
    CHECK(j["config"]["threshold"] == 0.1);
    // A flag overrides the defaults: at a 4 cm threshold nothing is within reach.
    REQUIRE(runCli("evaluate map --gt " + g + " --cloud " + c + " --threshold 0.04 --json " +
                       (dir / "strict.json").string(),
                   &out) == 0);
    j = nlohmann::json::parse(std::ifstream(dir / "strict.json"));
    CHECK(j["fscore_percent"].get<double>() == 0.0);
    // The mesh, sampled with settings from a YAML file.
    std::ofstream(dir / "eval.yaml") << "mesh_samples: 200000\nseed: 3\n";
    REQUIRE(runCli("evaluate map --gt " + g + " --mesh " + m + " --config " +
                       (dir / "eval.yaml").string() + " --json " + (dir / "mesh.json").string(),
                   &out) == 0);
    j = nlohmann::json::parse(std::ifstream(dir / "mesh.json"));
    CHECK(j["accuracy_m"].get<double>() == Approx(0.05).margin(0.001));
    CHECK(j["config"]["mesh_samples"] == 200000);
    // A single square has no ghost; a point map has no doubled-surface figure.
    CHECK(j["doubled_surface_percent"].get<double>() == 0.0);
    CHECK(j["mesh_area_m2"].get<double>() == Approx(0.99 * 0.99));
    CHECK(j["config"]["ghost_max"] == 0.5);
    CHECK(nlohmann::json::parse(std::ifstream(dir / "cloud.json"))["doubled_surface_percent"]
              .is_null());
    // The square and a copy 0.3 m below it: both layers doubled (all but a 0.1 m band at the
    // edges with the default patch, none beyond --ghost-max).
    lidarmesh::TriangleMesh two = square, below = square;
    for (auto& v : below.vertices) v.z() -= 0.3;
    two.append(below);
    const std::string t = (dir / "two.ply").string();
    lidarmesh::writePly(t, two);
    REQUIRE(runCli("evaluate map --gt " + g + " --mesh " + t +
                       " --samples 10000 --ghost-patch 0 "
                       "--json " +
                       (dir / "two.json").string(),
                   &out) == 0);
    CHECK_THAT(out, Catch::Contains("doubled"));
    j = nlohmann::json::parse(std::ifstream(dir / "two.json"));
    CHECK(j["doubled_surface_percent"].get<double>() == Approx(100.0));
    REQUIRE(runCli("evaluate map --gt " + g + " --mesh " + t +
                       " --samples 10000 --ghost-max 0.25 --json " + (dir / "two.json").string(),
                   &out) == 0);
    j = nlohmann::json::parse(std::ifstream(dir / "two.json"));
    CHECK(j["doubled_surface_percent"].get<double>() == 0.0);
    CHECK(runCli("evaluate map --gt " + g + " --mesh " + t + " --ghost-max 0.05", &out) == 2);
    CHECK_THAT(out, Catch::Contains("ghost_max"));
    // Usage and configuration errors exit 2.
    CHECK(runCli("evaluate map --gt " + g, &out) == 2);
    CHECK_THAT(out, Catch::Contains("--mesh") && Catch::Contains("--cloud"));
    CHECK(runCli("evaluate map --gt " + g + " --cloud " + c + " --mesh " + m, &out) == 2);
    CHECK(runCli("evaluate map --gt " + g + " --cloud " + c + " --threshold -1", &out) == 2);
    CHECK_THAT(out, Catch::Contains("threshold"));
    std::ofstream(dir / "typo.yaml") << "treshold: 0.05\n";
    CHECK(runCli("evaluate map --gt " + g + " --cloud " + c + " --config " +
                     (dir / "typo.yaml").string(),
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("typo.yaml:1") && Catch::Contains("treshold"));
    // A point cloud given as --mesh is a data error naming the file.
    CHECK(runCli("evaluate map --gt " + g + " --mesh " + c, &out) == 1);
    CHECK_THAT(out, Catch::Contains("model.ply") && Catch::Contains("--cloud"));
}

TEST_CASE("decimate writes a smaller mesh within its bound, and refuses bad arguments",
          "[cli][decimation]") {
    const auto dir = scratchDir("cli_decimate");
    // A 4 m x 4 m floor of 10 cm cells, 3200 triangles.
    lidarmesh::TriangleMesh floor;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) floor.vertices.emplace_back(0.1 * i, 0.1 * j, 0.0);
    for (int i = 0; i < 40; ++i) {
        for (int j = 0; j < 40; ++j) {
            const int v = i * 41 + j;
            floor.triangles.emplace_back(v, v + 41, v + 42);
            floor.triangles.emplace_back(v, v + 42, v + 1);
        }
    }
    const fs::path in = dir / "floor.ply", out_ply = dir / "compact.ply";
    lidarmesh::writePly(in.string(), floor);
    std::string out;
    REQUIRE(runCli("decimate " + in.string() + " --out " + out_ply.string() +
                       " --max-error 0.01 --json " + (dir / "d.json").string(),
                   &out) == 0);
    const lidarmesh::TriangleMesh compact = lidarmesh::readPly(out_ply.string());
    CHECK(compact.triangles.size() < floor.triangles.size() / 10);
    const auto j = nlohmann::json::parse(std::ifstream(dir / "d.json"));
    CHECK(j["input_triangles"] == 3200);
    CHECK(j["output_triangles"] == compact.triangles.size());
    CHECK(j["measured_error_m"].get<double>() <= 0.01);
    // The input as output, a negative bound, a missing mesh: usage errors, nothing written.
    CHECK(runCli("decimate " + in.string() + " --out " + in.string(), &out) == 2);
    CHECK_THAT(out, Catch::Contains("is the input mesh"));
    CHECK(
        runCli("decimate " + in.string() + " --out " + (dir / "x.ply").string() + " --max-error -1",
               &out) == 2);
    CHECK(runCli("decimate " + (dir / "none.ply").string() + " --out " + (dir / "x.ply").string(),
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("none.ply"));
    CHECK(!fs::exists(dir / "x.ply"));
    CHECK(lidarmesh::readPly(in.string()).triangles.size() == 3200);
}

TEST_CASE("run leaves out NaN points, says so once, and counts them in run.json",
          "[cli][sim][errors]") {
    const auto dir = scratchDir("cli_nan_points");
    std::string out;
    REQUIRE(runCli("simulate --world city --frames 4 --seed 2 --out " + (dir / "data").string(),
                   &out) == 0);
    // Scans 1 and 2 get no-return points, as a driver delivers them: NaN, and an Inf.
    const fs::path velodyne = dir / "data" / "sequences" / "00" / "velodyne";
    for (const char* name : {"000001.bin", "000002.bin"}) {
        std::fstream f(velodyne / name, std::ios::in | std::ios::out | std::ios::binary);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const float inf = std::numeric_limits<float>::infinity();
        for (int k = 0; k < 10; ++k) {
            f.seekp(16 * (100 * k + 7));
            f.write(reinterpret_cast<const char*>(k % 2 ? &nan : &inf), sizeof(float));
        }
    }
    const fs::path res = dir / "res";
    REQUIRE(runCli("run --config " + shippedConfig("frame_to_map.yaml") + " --data " +
                       (dir / "data").string() + " --sequence 00 --out " + res.string(),
                   &out) == 0);
    INFO(out);
    CHECK_THAT(out, Catch::Contains("000001.bin: 10 of") && Catch::Contains("NaN or Inf"));
    CHECK_THAT(out, Catch::Contains("20 points with NaN or Inf coordinates left out in 2 scans"));
    const nlohmann::json run = nlohmann::json::parse(std::ifstream(res / "run.json"));
    CHECK(run["non_finite_points"]["dropped"] == 20);
    CHECK(run["non_finite_points"]["scans"] == 2);
    CHECK(run["non_finite_points"]["max_in_a_scan"] == 10);
    CHECK(run["lost_frames"] == 0);
    CHECK(countLines(res / "poses.txt") == 4);
}
