// Every bad scan file is a DataError naming the file, what is wrong and what would be valid.
#include <filesystem>
#include <limits>

#include <catch2/catch.hpp>

#include "io/scan_file.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;
using Catch::Contains;

TEST_CASE("io: a truncated KITTI scan names its size and the record layout", "[io][errors]") {
    const auto root = test::sharedData("hdl64_clip0-7");
    if (!root) return;
    const fs::path bin = test::scratchDir("io_truncated") / "000000.bin";
    fs::copy_file(*root / "velodyne/000000.bin", bin);
    fs::permissions(bin, fs::perms::owner_write, fs::perm_options::add);
    fs::resize_file(bin, 1994688 - 7);
    REQUIRE_DATA_ERROR(
        readKittiBin(bin.string()),
        Contains(bin.string()) && Contains("1,994,681 bytes is not a multiple of 16 (x, y, z, "
                                           "reflectance float32)"));
}

TEST_CASE("io: a .bin whose size is not a multiple of 16 is refused", "[io][errors]") {
    const fs::path bin = test::scratchDir("io_not16") / "scan.bin";
    test::writeFloats(bin, {1, 2, 3, 0, 4});  // one point and a stray float
    REQUIRE_DATA_ERROR(readScanFile(bin.string()),
                       Contains(bin.string()) && Contains("20 bytes is not a multiple of 16"));
}

TEST_CASE("io: NaN and Inf points are left out and counted; a scan of only those is refused",
          "[io][errors]") {
    const fs::path dir = test::scratchDir("io_nan");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    test::writeFloats(dir / "scan.bin", {1, 2,   3,   0.5F,   //
                                         4, 5,   6,   0.25F,  //
                                         7, nan, 9,   0,      //
                                         1, 1,   1,   0.75F,  //
                                         2, 2,   inf, 0});
    const std::string path = (dir / "scan.bin").string();
    const Scan scan = readKittiBin(path);
    REQUIRE(scan.size() == 3);
    CHECK(scan.non_finite_dropped == 2);
    CHECK(scan.points[2] == Eigen::Vector3d(1, 1, 1));
    // Each point keeps its own intensity.
    CHECK(scan.intensities == std::vector<float>{0.5F, 0.25F, 0.75F});
    test::writeFloats(dir / "none.bin", {nan, 0, 0, 0, 0, inf, 0, 0});
    const std::string none = (dir / "none.bin").string();
    REQUIRE_DATA_ERROR(readScanFile(none), Contains(none) &&
                                               Contains("all 2 points have NaN or Inf") &&
                                               Contains("at least one finite point"));
}

TEST_CASE("io: an empty scan file is refused", "[io][errors]") {
    const fs::path bin = test::scratchDir("io_empty") / "000000.bin";
    test::writeText(bin, "");
    REQUIRE_DATA_ERROR(readScanFile(bin.string()),
                       Contains(bin.string()) && Contains("empty scan (0 points)"));
}

TEST_CASE("io: a missing scan file is refused", "[io][errors]") {
    const std::string path = (test::scratchDir("io_missing") / "nothing.bin").string();
    REQUIRE_DATA_ERROR(readKittiBin(path), Contains(path) && Contains("file not found"));
    REQUIRE_DATA_ERROR(readScanFile(path + ".pcd"), Contains("nothing.bin.pcd"));
}

TEST_CASE("io: an unknown scan extension lists the valid ones", "[io][errors]") {
    const fs::path xyz = test::scratchDir("io_ext") / "scan.xyz";
    test::writeText(xyz, "1 2 3\n");
    REQUIRE_DATA_ERROR(readScanFile(xyz.string()), Contains(xyz.string()) &&
                                                       Contains("unknown extension '.xyz'") &&
                                                       Contains(".bin (KITTI), .ply, .pcd"));
}

TEST_CASE("io: a PLY scan with a bad header or truncated body is refused", "[io][errors]") {
    const fs::path dir = test::scratchDir("io_bad_ply");
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    test::writeText(dir / "short.ply", header + std::string(2 * 12 + 5, '\0'));
    REQUIRE_DATA_ERROR(
        readScanFile((dir / "short.ply").string()),
        Contains("short.ply") && Contains("declares 3 'vertex' items") && Contains("truncated"));

    test::writeText(dir / "type.ply",
                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n1\n");
    REQUIRE_DATA_ERROR(readScanFile((dir / "type.ply").string()),
                       Contains("type.ply") && Contains("header line 4") &&
                           Contains("unknown property type 'real'"));

    test::writeText(dir / "text.ply",
                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nproperty float z\nend_header\n1 2 oops\n");
    REQUIRE_DATA_ERROR(readScanFile((dir / "text.ply").string()),
                       Contains("text.ply:8") && Contains("'oops' is not a number"));

    test::writeText(dir / "noply.ply", "solid cube\nfacet normal 0 0 1\n");
    REQUIRE_DATA_ERROR(readScanFile((dir / "noply.ply").string()),
                       Contains("not a PLY file") && Contains("expected 'ply'"));
}
