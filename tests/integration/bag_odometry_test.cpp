// A ROS bag of a simulated drive runs exactly as the KITTI folder of the same scans: for each
// driver layout, the bag written from the KITTI scans gives bit-identical poses with per-point
// deskewing (preprocess.deskew: times), and an xyzi bag those of deskew: azimuth. About 6 s on
// 2 idle cores (7 runs of 5 frames).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "io/bag_writer.hpp"
#include "io/kitti_sequence.hpp"
#include "pipelines/odometry/run_sequence.hpp"
#include "sim/simulate_sequence.hpp"
#include "support/test_data.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

constexpr int kFrames = 5;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// frame_to_map.yaml with the given deskewing.
fs::path deskewConfig(const fs::path& dir, const std::string& deskew) {
    const fs::path path = dir / ("frame_to_map_" + deskew + ".yaml");
    std::ofstream(path) << "base: " << LIDARMESH_SOURCE_DIR << "/configs/frame_to_map.yaml\n"
                        << "preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.25, "
                           "map_points: source, deskew: "
                        << deskew << "}\n";
    return path;
}

// poses_hex.txt of `run` on `data` (a KITTI sequence folder or a bag).
std::string runPoses(const fs::path& config, const fs::path& data, const std::string& topic,
                     const fs::path& out) {
    RunOptions o;
    o.config_file = config.string();
    o.data = data.string();
    o.topic = topic;
    o.out_dir = out.string();
    o.progress = false;
    const RunSummary s = runSequence(o);
    REQUIRE(s.frames == kFrames);
    REQUIRE(s.lost_frames == 0);
    return readText(out / "poses_hex.txt");
}

}  // namespace

TEST_CASE("run on a bag gives the poses of run on the KITTI folder of the same scans",
          "[bag][integration]") {
    const fs::path dir = test::scratchDir("bag_odometry");
    sim::SimulationConfig c = sim_test::quickCity(kFrames);
    c.lidar.motion_distortion = true;
    c.ground_truth.enabled = false;
    sim::simulateSequence(c, (dir / "kitti").string());
    const fs::path sequence = dir / "kitti" / "sequences" / "00";
    const KittiSequence kitti(sequence.string(), "00");

    const fs::path times = deskewConfig(dir, "times");
    const std::string expected = runPoses(times, sequence, "", dir / "run_kitti");
    REQUIRE(std::count(expected.begin(), expected.end(), '\n') == kFrames);
    // The per-point times count: without deskewing the poses differ. (Deskewing by azimuth
    // gives the same poses as by time here: the simulated sweep turns at a constant rate.)
    REQUIRE(runPoses(deskewConfig(dir, "none"), sequence, "", dir / "run_none") != expected);
    for (const std::string layout : {"velodyne", "ouster", "hesai", "livox", "xyzi"}) {
        INFO(layout);
        const fs::path bag = dir / (layout + ".bag");
        BagWriter writer(bag.string(), "/points", parsePointLayout(layout));
        for (std::size_t i = 0; i < kitti.size(); ++i) writer.write(kitti.read(i).scan);
        writer.commit();
        if (layout == "xyzi") {
            const fs::path azimuth = deskewConfig(dir, "azimuth");
            const std::string from_azimuth =
                runPoses(azimuth, sequence, "", dir / "run_kitti_azimuth");
            CHECK(runPoses(azimuth, bag, "/points", dir / "run_xyzi") == from_azimuth);
        } else {
            CHECK(runPoses(times, bag, "/points", dir / ("run_" + layout)) == expected);
        }
    }
}
