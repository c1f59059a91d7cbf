// KittiSequence and openScanSource on real KITTI frames (../shared/data/kitti00_frames0-7).
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/kitti_sequence.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

TEST_CASE("io: KITTI sequence 00 frames 0-7 read with LiDAR-frame ground truth", "[io][kitti]") {
    const auto root = test::sharedData("kitti00_frames0-7");
    if (!root) return;
    const KittiSequence seq(root->string(), "00");

    REQUIRE(seq.size() == 8);
    const Frame first = seq.read(0);
    CHECK(first.scan.size() == 124668);
    CHECK(first.scan.intensities.size() == 124668);
    CHECK(first.scan.stamp == 0.0);
    CHECK(fs::path(first.source).filename() == "000000.bin");
    // An HDL-64E sees up to ~120 m and reflectance is in [0, 1].
    for (std::size_t i = 0; i < first.scan.size(); i += 97) {
        CHECK(first.scan.points[i].norm() < 130.0);
        CHECK(first.scan.intensities[i] >= 0.0f);
        CHECK(first.scan.intensities[i] <= 1.0f);
    }

    REQUIRE(seq.groundTruth());
    const Trajectory& gt = *seq.groundTruth();
    REQUIRE(gt.size() == 8);
    CHECK(gt.poses[0].matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-6));
    REQUIRE(first.ground_truth);
    CHECK(first.ground_truth->matrix() == gt.poses[0].matrix());
    // The car drives ~6 m straight ahead, i.e. along the LiDAR's x axis (forward); in the
    // camera frame this would be z, so this also checks the Tr conversion.
    const Eigen::Vector3d last = gt.poses[7].translation();
    CHECK(last.x() > 5.0);
    CHECK(last.x() < 7.0);
    CHECK(std::abs(last.y()) < 0.5);
    CHECK(std::abs(last.z()) < 0.5);
    CHECK(gt.stamps[7] == Approx(0.7));
    CHECK_THAT(seq.description(), Catch::Contains("sequence 00 (8 frames"));
}

TEST_CASE("io: KITTI frames are read on demand, one file per read", "[io][kitti]") {
    const auto root = test::sharedData("kitti00_frames0-7");
    if (!root) return;
    // A copy whose frames 0-6 are corrupt: opening it and reading frame 7 must not touch them.
    const fs::path copy = test::scratchDir("io_kitti_lazy");
    test::copyWritable(*root, copy);
    for (int i = 0; i < 7; ++i) {
        const fs::path bin =
            copy / "sequences/00/velodyne" / ("00000" + std::to_string(i) + ".bin");
        fs::resize_file(bin, 7);
    }
    const auto source = openScanSource(copy.string(), "00");
    REQUIRE(source->size() == 8);
    const Frame frame = source->read(7);
    CHECK(frame.index == 7);
    CHECK(frame.scan.size() == 1964240 / 16);
    CHECK(frame.scan.stamp == Approx(0.7));
    REQUIRE(frame.ground_truth);
    CHECK(frame.ground_truth->translation().x() > 5.0);
    REQUIRE_DATA_ERROR(source->read(0), Catch::Contains("000000.bin"));
    CHECK_THROWS_AS(source->read(8), std::out_of_range);
}

TEST_CASE("io: openScanSource accepts the KITTI sequence folder itself", "[io][kitti]") {
    const auto root = test::sharedData("kitti00_frames0-7");
    if (!root) return;
    // sequences/00 holds velodyne/ and calib.txt; its poses are at ../../poses/00.txt (found
    // also when the folder is given with a trailing slash).
    const auto source = openScanSource((*root / "sequences" / "00").string() + "/");
    REQUIRE(source->size() == 8);
    REQUIRE(source->groundTruth());
    CHECK(source->groundTruth()->poses[7].translation().x() > 5.0);
    CHECK_THAT(source->description(), Catch::Contains("sequence 00"));
}

TEST_CASE("io: a KITTI root without a sequence name lists the sequences", "[io][kitti]") {
    const auto root = test::sharedData("kitti00_frames0-7");
    if (!root) return;
    REQUIRE_DATA_ERROR(openScanSource(root->string()),
                       Catch::Contains("choose a sequence") && Catch::Contains("available: 00"));
    REQUIRE_DATA_ERROR(KittiSequence(root->string(), "05"),
                       Catch::Contains("no sequence '05'") && Catch::Contains("available: 00"));
}
