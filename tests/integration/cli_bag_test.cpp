// `simulate --format bag` and `run --data drive.bag --topic`, as a new user tries the bag path:
// the bag runs to the poses of the KITTI folder of the same simulation, a missing or wrong
// topic exits 2 listing the point cloud topics, a bad bag exits 1 with one line.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("simulate --format bag runs like the KITTI folder of the same simulation",
          "[cli][bag][sim]") {
    const fs::path dir = scratchDir("cli_bag");
    const std::string sim =
        "simulate --world city --frames 4 --seed 3 --motion-distortion --no-ground-truth --out ";
    std::string out;
    REQUIRE(runCli(sim + (dir / "kitti").string(), &out) == 0);
    REQUIRE(runCli(sim + (dir / "bag").string() + " --format bag", &out) == 0);
    INFO(out);
    CHECK_THAT(out, Catch::Contains("drive.bag: topic /points, velodyne layout"));
    const fs::path bag = dir / "bag" / "drive.bag";
    REQUIRE(fs::exists(bag));
    CHECK(fs::exists(dir / "bag" / "poses.txt"));
    CHECK(fs::exists(dir / "bag" / "world.ply"));
    CHECK_FALSE(fs::exists(dir / "bag" / "sequences"));

    const fs::path config = dir / "deskew_times.yaml";
    std::ofstream(config) << "base: " << LIDARMESH_SOURCE_DIR << "/configs/frame_to_map.yaml\n"
                          << "preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.25, "
                             "map_points: source, deskew: times}\n";
    const std::string run = "run --config " + config.string() + " --data ";
    REQUIRE(runCli(run + (dir / "kitti").string() + " --sequence 00 --out " +
                       (dir / "run_kitti").string(),
                   &out) == 0);
    REQUIRE(runCli(run + bag.string() + " --topic /points --poses " +
                       (dir / "bag" / "poses.txt").string() + " --out " +
                       (dir / "run_bag").string(),
                   &out) == 0);
    const std::string poses = readText(dir / "run_bag" / "poses_hex.txt");
    CHECK(lines(poses) == 4);
    CHECK(poses == readText(dir / "run_kitti" / "poses_hex.txt"));
    std::ifstream in(dir / "run_bag" / "run.json");
    const nlohmann::json info = nlohmann::json::parse(in);
    CHECK(info["topic"] == "/points");
    CHECK_THAT(info["data"].get<std::string>(),
               Catch::Contains("ROS bag") && Catch::Contains("velodyne: time"));
    CHECK(info["metrics"]["rpe_t_mean_m"].get<double>() < 0.05);  // --poses: ground truth

    // Without --topic, or a wrong one: exit 2, one line listing the point cloud topics.
    for (const std::string topic : {"", " --topic /velodyne_points"}) {
        CHECK(runCli(run + bag.string() + topic + " --out " + (dir / "r").string(), &out) == 2);
        CHECK_THAT(out, Catch::Contains("point cloud topics: /points (4 messages)"));
        CHECK(lines(out) == 1);
    }
    // A truncated bag: exit 1, one line naming the topic and the message cut.
    const fs::path cut = dir / "cut.bag";
    fs::copy_file(bag, cut);
    fs::resize_file(cut, fs::file_size(bag) / 2);
    CHECK(runCli(run + cut.string() + " --topic /points --out " + (dir / "r").string(), &out) == 1);
    CHECK_THAT(out, Catch::Contains("truncated ROS 1 bag") && Catch::Contains("of topic /points") &&
                        Catch::Contains("complete"));
    CHECK(lines(out) == 1);
    // A layout with per-point times needs them.
    CHECK(runCli("simulate --frames 1 --format bag --bag-layout ouster --out " +
                     (dir / "no_times").string(),
                 &out) == 2);
    CHECK_THAT(out, Catch::Contains("--motion-distortion"));
}
