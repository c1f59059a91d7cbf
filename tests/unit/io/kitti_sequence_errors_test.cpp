// Inconsistent KITTI layouts: each is one DataError naming the file and both sides of the
// mismatch.
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/kitti_sequence.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;
using Catch::Contains;

namespace {

// ROOT/sequences/00 with `scans` small scans, and optionally poses and a calibration.
fs::path makeKittiRoot(const std::string& tag, int scans, int poses, bool calib) {
    const fs::path root = test::scratchDir(tag);
    for (int i = 0; i < scans; ++i)
        writeKittiScan((root / "sequences/00").string(), i, test::helixScan(50));
    if (poses > 0) {
        std::string text;
        for (int i = 0; i < poses; ++i) text += test::kittiPoseLine(0.5 * i);
        test::writeText(root / "poses/00.txt", text);
    }
    if (calib) test::writeText(root / "sequences/00/calib.txt", "Tr: 0 -1 0 0 0 0 -1 0 1 0 0 0\n");
    return root;
}

}  // namespace

TEST_CASE("io: KITTI poses without calib.txt are refused, naming both", "[io][errors][kitti]") {
    const fs::path root = makeKittiRoot("io_no_calib", 3, 3, false);
    REQUIRE_DATA_ERROR(KittiSequence(root.string(), "00"),
                       Contains("sequences/00/calib.txt: not found") &&
                           Contains("needed to convert") && Contains("poses/00.txt") &&
                           Contains("from the camera to the LiDAR frame"));
}

TEST_CASE("io: a KITTI sequence without poses or calib has no ground truth", "[io][kitti]") {
    const fs::path root = makeKittiRoot("io_no_gt", 3, 0, false);
    const KittiSequence seq(root.string(), "00");
    CHECK(seq.size() == 3);
    CHECK_FALSE(seq.groundTruth());
    CHECK_FALSE(seq.read(2).ground_truth);
}

TEST_CASE("io: KITTI pose count must match the scan count", "[io][errors][kitti]") {
    const fs::path root = makeKittiRoot("io_pose_count", 3, 2, true);
    REQUIRE_DATA_ERROR(KittiSequence(root.string(), "00"),
                       Contains("poses/00.txt") && Contains("2 poses for 3 scans"));
}

TEST_CASE("io: a KITTI calibration converts camera poses to the LiDAR frame", "[io][kitti]") {
    // Tr maps LiDAR x (forward) to camera z: a camera moving along z moves along LiDAR x.
    const fs::path root = makeKittiRoot("io_calib", 3, 0, true);
    test::writeText(root / "poses/00.txt",
                    "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n");
    const KittiSequence seq(root.string(), "00");
    REQUIRE(seq.groundTruth());
    CHECK(seq.groundTruth()->poses[2].translation().isApprox(Eigen::Vector3d(2, 0, 0), 1e-12));
}

TEST_CASE("io: bad KITTI calibration files are refused", "[io][errors][kitti]") {
    const fs::path dir = test::scratchDir("io_bad_calib");
    test::writeText(dir / "no_tr.txt",
                    "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nP1: 1 0 0 0 0 1 0 0 0 0 1 0\n");
    REQUIRE_DATA_ERROR(
        readKittiCalibration((dir / "no_tr.txt").string()),
        Contains("no_tr.txt") && Contains("no 'Tr:' line") && Contains("found only P0, P1"));
    test::writeText(dir / "short_tr.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 1 0 0 0 0 1 0 0 0\n");
    REQUIRE_DATA_ERROR(readKittiCalibration((dir / "short_tr.txt").string()),
                       Contains("short_tr.txt:2") && Contains("has 9 numbers; expected 12"));
    REQUIRE_DATA_ERROR(readKittiCalibration((dir / "missing.txt").string()),
                       Contains("missing.txt") && Contains("not found"));
}

TEST_CASE("io: a bad KITTI pose line is refused with file and line", "[io][errors][kitti]") {
    const fs::path dir = test::scratchDir("io_bad_pose");
    const std::string path = (dir / "00.txt").string();
    test::writeText(path, test::kittiPoseLine(0) + "1 0 0 0 0 1 0 0 0 0 1\n");
    REQUIRE_DATA_ERROR(readKittiPoses(path),
                       Contains(path + ":2:") && Contains("11 numbers; a KITTI pose line is 12"));
    test::writeText(path,
                    test::kittiPoseLine(0) + test::kittiPoseLine(1) + "1 0 0 x 0 1 0 0 0 0 1 0\n");
    REQUIRE_DATA_ERROR(readKittiPoses(path),
                       Contains(path + ":3:") && Contains("'x' is not a number"));
}

TEST_CASE("io: sidecars must have one value per point", "[io][errors][kitti]") {
    const fs::path seq = test::scratchDir("io_bad_sidecar");
    writeKittiScan(seq.string(), 0, test::helixScan(4));
    test::writeFloats(seq / "timestamps/000000.bin", {0.0f, 0.01f, 0.02f});
    const KittiSequence kitti(seq.string(), "");
    REQUIRE_DATA_ERROR(kitti.read(0), Contains("timestamps/000000.bin") && Contains("3 values") &&
                                          Contains("has 4 points"));
}

TEST_CASE("io: times.txt must have one stamp per scan", "[io][errors][kitti]") {
    const fs::path seq = test::scratchDir("io_bad_times");
    for (int i = 0; i < 3; ++i) writeKittiScan(seq.string(), i, test::helixScan(4));
    test::writeText(seq / "times.txt", "0.0\n0.1\n");
    REQUIRE_DATA_ERROR(KittiSequence(seq.string(), ""),
                       Contains("times.txt") && Contains("2 stamps for 3 scans"));
}

TEST_CASE("io: a folder that is no scan source says what was expected", "[io][errors]") {
    const fs::path dir = test::scratchDir("io_no_scans");
    test::writeText(dir / "notes.txt", "nothing here\n");
    REQUIRE_DATA_ERROR(openScanSource(dir.string()), Contains(dir.string()) &&
                                                         Contains("no scan files") &&
                                                         Contains("sequences/NN/velodyne"));
    REQUIRE_DATA_ERROR(openScanSource((dir / "absent").string()), Contains("no such folder"));
}

TEST_CASE("io: a folder named like a scan is refused, not skipped", "[io][errors][badinput]") {
    // Skipped, it shifted every later scan against its pose and its stamp.
    const fs::path root = makeKittiRoot("io_folder_as_scan", 3, 3, true);
    const fs::path velodyne = root / "sequences/00/velodyne";
    fs::remove(velodyne / "000001.bin");
    fs::create_directory(velodyne / "000001.bin");
    REQUIRE_DATA_ERROR(KittiSequence(root.string(), "00"),
                       Contains("000001.bin: not a regular file; expected a KITTI .bin scan"));
    REQUIRE_DATA_ERROR(openScanSource(velodyne.string(), "", "", ""),
                       Contains("000001.bin: not a regular file; expected a .bin, .ply or "
                                ".pcd scan"));
}
