// The lidarmesh command line as a user meets it: --help everywhere, one clear line and exit
// code 2 for configuration errors (before any data is read), 1 for bad data, and a complete,
// self-describing run folder.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {
std::string config(const std::string& name) {
    return std::string(LIDARMESH_SOURCE_DIR) + "/configs/" + name;
}
std::size_t countLines(const fs::path& p) {
    std::ifstream in(p);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}
}  // namespace

TEST_CASE("--help works for the tool and every subcommand", "[cli]") {
    for (const std::string cmd : {"", "run", "simulate", "evaluate", "bench", "stages"}) {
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
    CHECK_THAT(out, Catch::Contains("typo.yaml:3") &&
                        Catch::Contains("registration.kernel.type") &&
                        Catch::Contains("unknown kernel type 'hubber'") &&
                        Catch::Contains("valid types: cauchy, geman_mcclure, huber"));
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("Usage errors exit 2, data errors exit 1", "[cli]") {
    const auto dir = scratchDir("cli_codes");
    std::string out;
    CHECK(runCli("run --config " + config("frame_to_map.yaml"), &out) == 2);  // no --data
    CHECK(runCli("frobnicate", &out) == 2);
    CHECK(runCli("run --config " + config("frame_to_map.yaml") + " --data " + dir.string() +
                     " --frames 5:2",
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("--frames"));
    // A folder with one truncated scan: a data error naming the file.
    std::ofstream(dir / "000000.bin", std::ios::binary) << std::string(17, '\0');
    CHECK(runCli("run --config " + config("frame_to_map.yaml") + " --data " + dir.string() +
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
    REQUIRE(runCli("run --config " + config("frame_to_map.yaml") + " --data " +
                       (dir / "data").string() + " --sequence 00 --frames 1:6 --out " + res.string(),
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
    CHECK_THAT(out, Catch::Contains("ray_cast") && Catch::Contains("welsch") &&
                        Catch::Contains("density_quantile") && Catch::Contains("max_distance"));
    CHECK(runCli("stages kernels", &out) == 2);
    CHECK_THAT(out, Catch::Contains("valid: normals, association"));
}
