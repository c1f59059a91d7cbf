// FolderSource: every .bin/.ply/.pcd of a folder, by name, with optional LiDAR-frame poses.
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/folder_source.hpp"
#include "io/point_cloud_io.hpp"
#include "io/scan_file.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

// a.bin (10 points), b.ply (20), c.bin (30), plus a file that is not a scan.
fs::path makeFolder(const std::string& tag) {
    const fs::path dir = test::scratchDir(tag);
    writeKittiBin((dir / "c.bin").string(), test::helixScan(30));
    writeKittiBin((dir / "a.bin").string(), test::helixScan(10));
    writePointCloudPly((dir / "b.PLY").string(), test::helixScan(20).points);
    test::writeText(dir / "readme.txt", "not a scan\n");
    return dir;
}

}  // namespace

TEST_CASE("io: a folder of scans is read in name order with TUM ground truth", "[io][folder]") {
    const fs::path dir = makeFolder("io_folder");
    Trajectory poses;
    for (int i = 0; i < 3; ++i) {
        poses.poses.emplace_back(Eigen::Matrix3d::Identity(), Eigen::Vector3d(i, 0, 0));
        poses.stamps.push_back(100.0 + 0.05 * i);
    }
    const std::string tum = (dir / "gt.tum").string();
    writeTumPoses(tum, poses);

    const auto source = openScanSource(dir.string(), "", tum);
    REQUIRE(source->size() == 3);
    CHECK(source->read(0).scan.size() == 10);
    CHECK(source->read(1).scan.size() == 20);
    const Frame last = source->read(2);
    CHECK(last.scan.size() == 30);
    CHECK(fs::path(last.source).filename() == "c.bin");
    CHECK(last.scan.stamp == Approx(100.1));
    REQUIRE(last.ground_truth);
    CHECK(last.ground_truth->translation().x() == Approx(2.0));
    CHECK_THAT(source->description(), Catch::Contains("(3 frames, ground truth"));
}

TEST_CASE("io: a folder without poses has no ground truth and 10 Hz stamps", "[io][folder]") {
    const FolderSource source(makeFolder("io_folder_no_gt").string());
    CHECK_FALSE(source.groundTruth());
    CHECK(source.read(2).scan.stamp == Approx(0.2));
}

TEST_CASE("io: folder poses must match the scan count", "[io][folder][errors]") {
    const fs::path dir = makeFolder("io_folder_count");
    const std::string kitti = (dir / "poses.txt").string();
    test::writeText(kitti, test::kittiPoseLine(0) + test::kittiPoseLine(1));
    REQUIRE_DATA_ERROR(FolderSource(dir.string(), kitti),
                       Catch::Contains("poses.txt") && Catch::Contains("2 poses for 3 scans"));
}
