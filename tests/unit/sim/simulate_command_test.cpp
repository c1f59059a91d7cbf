// `lidarmesh simulate`: help, a run, and clear errors with exit code 2 for bad options.

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;

TEST_CASE("lidarmesh simulate --help describes the command", "[sim][cli]") {
    std::string out;
    REQUIRE(runCli("simulate --help", &out) == 0);
    CHECK(out.find("--world") != std::string::npos);
    CHECK(out.find("--sensor") != std::string::npos);
    CHECK(out.find("--motion-distortion") != std::string::npos);
}

TEST_CASE("lidarmesh simulate writes a KITTI sequence", "[sim][cli]") {
    const auto dir = scratchDir("sim_cli");
    std::string out;
    REQUIRE(runCli("simulate --world wall --sensor tof --frames 2 --seed 3 --out " + dir.string(),
                   &out) == 0);
    CHECK(out.find("simulated 2 frames") != std::string::npos);
    for (const char* f : {"sequences/00/velodyne/000001.bin", "sequences/00/calib.txt",
                          "poses/00.txt", "world.ply", "ground_truth.ply", "simulation.yaml"}) {
        INFO(f);
        CHECK(std::filesystem::exists(dir / f));
    }
    // simulation.yaml runs again as a configuration.
    const auto again = scratchDir("sim_cli_again");
    CHECK(runCli("simulate --config " + (dir / "simulation.yaml").string() + " --out " +
                     again.string(),
                 &out) == 0);
}

TEST_CASE("bad simulate options exit with 2 and say what is wrong", "[sim][cli]") {
    const std::string out_dir = scratchDir("sim_cli_bad").string();
    struct Case {
        std::string args, says;
    };
    const auto config = scratchDir("sim_cli_cfg") / "bad.yaml";
    std::ofstream(config) << "world: city\nlidar:\n  range_noise: -1\n  beems: 64\n";
    const Case cases[] = {
        {"--world moon", "moon"},
        {"--frames 0", "--frames"},
        {"--config /no/such/file.yaml", "/no/such/file.yaml"},
        {"--config " + config.string(), "beems"},
        {"--world rural --dynamic", "--dynamic"},
        {"--sensor tof --motion-distortion", "--motion-distortion"},
    };
    for (const Case& c : cases) {
        INFO(c.args);
        std::string out;
        CHECK(runCli("simulate --out " + out_dir + " " + c.args, &out) == 2);
        CHECK(out.find(c.says) != std::string::npos);
    }
    std::string out;
    CHECK(runCli("simulate --world city", &out) == 2);  // --out is required
    CHECK(out.find("--out") != std::string::npos);
}
