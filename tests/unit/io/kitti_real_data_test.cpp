// The readers on real HDL-64E scans (../shared/data/hdl64_clip0-7: 8 KITTI .bin scans with no
// ground truth). The KITTI layout cases build a sequence folder from those scans, with an
// identity calib.txt and a made-up poses file that only checks how poses are found and
// converted (it is no one's trajectory).
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "io/kitti_sequence.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

// scratch/sequences/00/{velodyne, calib.txt} and scratch/poses/00.txt: 0.8 m a frame along
// the LiDAR's x axis (the camera's z, through the identity Tr).
fs::path kittiLayout(const fs::path& clip, const std::string& name) {
    const fs::path root = test::scratchDir(name);
    const fs::path seq = root / "sequences" / "00";
    fs::create_directories(seq);
    test::copyWritable(clip / "velodyne", seq / "velodyne");
    std::ofstream(seq / "calib.txt") << "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";
    fs::create_directories(root / "poses");
    std::ofstream poses(root / "poses" / "00.txt");
    for (int i = 0; i < 8; ++i) poses << "1 0 0 " << 0.8 * i << " 0 1 0 0 0 0 1 0\n";
    return root;
}

}  // namespace

TEST_CASE("io: the real HDL-64E clip reads as a folder of scans, without ground truth",
          "[io][kitti]") {
    const auto root = test::sharedData("hdl64_clip0-7");
    if (!root) return;
    const auto source = openScanSource(root->string());
    REQUIRE(source->size() == 8);
    CHECK_FALSE(source->groundTruth());
    const Frame first = source->read(0);
    CHECK(first.scan.size() == 124668);
    CHECK(first.scan.intensities.size() == 124668);
    CHECK(fs::path(first.source).filename() == "000000.bin");
    CHECK_FALSE(first.ground_truth);
    // An HDL-64E sees up to ~120 m and reflectance is in [0, 1].
    for (std::size_t i = 0; i < first.scan.size(); i += 97) {
        CHECK(first.scan.points[i].norm() < 130.0);
        CHECK(first.scan.intensities[i] >= 0.0f);
        CHECK(first.scan.intensities[i] <= 1.0f);
    }
}

TEST_CASE("io: real scans are read on demand, one file per read", "[io][kitti]") {
    const auto root = test::sharedData("hdl64_clip0-7");
    if (!root) return;
    // A copy whose frames 0-6 are corrupt: opening it and reading frame 7 must not touch them.
    const fs::path copy = test::scratchDir("io_kitti_lazy");
    test::copyWritable(*root, copy);
    for (int i = 0; i < 7; ++i) {
        fs::resize_file(copy / "velodyne" / ("00000" + std::to_string(i) + ".bin"), 7);
    }
    const auto source = openScanSource(copy.string());
    REQUIRE(source->size() == 8);
    const Frame frame = source->read(7);
    CHECK(frame.index == 7);
    CHECK(frame.scan.size() == 1964240 / 16);
    REQUIRE_DATA_ERROR(source->read(0), Catch::Contains("000000.bin"));
    CHECK_THROWS_AS(source->read(8), std::out_of_range);
}

TEST_CASE("io: a KITTI sequence of real scans, its poses in the LiDAR frame", "[io][kitti]") {
    const auto clip = test::sharedData("hdl64_clip0-7");
    if (!clip) return;
    const fs::path root = kittiLayout(*clip, "io_kitti_layout");
    const KittiSequence seq(root.string(), "00");
    REQUIRE(seq.size() == 8);
    const Frame first = seq.read(0);
    CHECK(first.scan.size() == 124668);
    CHECK(first.scan.stamp == 0.0);
    REQUIRE(seq.groundTruth());
    const Trajectory& poses = *seq.groundTruth();
    REQUIRE(poses.size() == 8);
    CHECK(poses.poses[0].matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-6));
    REQUIRE(first.ground_truth);
    CHECK(first.ground_truth->matrix() == poses.poses[0].matrix());
    CHECK(poses.poses[7].translation().x() == Approx(5.6));
    CHECK(poses.stamps[7] == Approx(0.7));
    CHECK_THAT(seq.description(), Catch::Contains("sequence 00 (8 frames"));
}

TEST_CASE("io: openScanSource accepts the KITTI sequence folder itself", "[io][kitti]") {
    const auto clip = test::sharedData("hdl64_clip0-7");
    if (!clip) return;
    const fs::path root = kittiLayout(*clip, "io_kitti_folder");
    // sequences/00 holds velodyne/ and calib.txt; its poses are at ../../poses/00.txt (found
    // also when the folder is given with a trailing slash).
    const auto source = openScanSource((root / "sequences" / "00").string() + "/");
    REQUIRE(source->size() == 8);
    REQUIRE(source->groundTruth());
    CHECK(source->groundTruth()->poses[7].translation().x() == Approx(5.6));
    CHECK_THAT(source->description(), Catch::Contains("sequence 00"));
}

TEST_CASE("io: a KITTI root without a sequence name lists the sequences", "[io][kitti]") {
    const auto clip = test::sharedData("hdl64_clip0-7");
    if (!clip) return;
    const fs::path root = kittiLayout(*clip, "io_kitti_root");
    REQUIRE_DATA_ERROR(openScanSource(root.string()),
                       Catch::Contains("choose a sequence") && Catch::Contains("available: 00"));
    REQUIRE_DATA_ERROR(KittiSequence(root.string(), "05"),
                       Catch::Contains("no sequence '05'") && Catch::Contains("available: 00"));
}
