// The readers' byte entry points (what the fuzz targets of tests/fuzz call) read what the file
// readers read, and the inputs the fuzzing and its review turned up are typed errors that name
// the file and what would be valid.
#include <chrono>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "io/detail/files.hpp"
#include "io/kitti_sequence.hpp"
#include "io/mesh_io.hpp"
#include "io/scan_file.hpp"
#include "io/trajectory_io.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;
using Catch::Contains;

namespace {

const fs::path kCorpus = fs::path(LIDARMESH_SOURCE_DIR) / "tests/fuzz/corpus";
const fs::path kRegressions = fs::path(LIDARMESH_SOURCE_DIR) / "tests/fuzz/regressions";

std::string bytesOf(const fs::path& p) { return io_detail::readFileBytes(p.string()); }

}  // namespace

TEST_CASE("io: the byte entry points read what the file readers read", "[io][fuzz]") {
    const fs::path bin = kCorpus / "kitti_bin/three_points.bin";
    CHECK(parseKittiBin(bytesOf(bin), bin.string()).points == readKittiBin(bin.string()).points);

    for (const char* name : {"ascii_mesh.ply", "binary_mesh.ply"}) {
        const fs::path ply = kCorpus / "ply" / name;
        const TriangleMesh a = parsePly(bytesOf(ply), ply.string());
        const TriangleMesh b = readPly(ply.string());
        CHECK(a.vertices == b.vertices);
        CHECK(a.triangles == b.triangles);
        CHECK(a.vertex_attributes == b.vertex_attributes);
        CHECK(parsePlyScan(bytesOf(ply), ply.string()).points == readScanFile(ply.string()).points);
    }
    CHECK(readPly((kCorpus / "ply/ascii_mesh.ply").string()).triangles.size() ==
          3);  // a quad is two

    const fs::path kitti = kCorpus / "poses/kitti.txt", tum = kCorpus / "poses/tum.txt";
    CHECK(parsePoses(bytesOf(kitti), "k").size() == readPoses(kitti.string()).size());
    CHECK(parseTumPoses(bytesOf(tum), "t").stamps == readTumPoses(tum.string()).stamps);

    const fs::path calib = kCorpus / "kitti_calib/kitti_odometry.txt";
    CHECK(parseKittiCalibration(bytesOf(calib), "c").matrix() ==
          readKittiCalibration(calib.string()).matrix());
}

TEST_CASE("io: a PLY face index that is NaN or not an integer is refused, naming the face",
          "[io][errors][fuzz]") {
    const fs::path nan = kRegressions / "ply/nan_face_index.ply";
    REQUIRE_DATA_ERROR(readPly(nan.string()), Contains(nan.string()) &&
                                                  Contains("face 0 references vertex nan") &&
                                                  Contains("valid indices are integers 0..2"));
    const fs::path half = kRegressions / "ply/fractional_face_index.ply";
    REQUIRE_DATA_ERROR(readPly(half.string()), Contains("face 0 references vertex 1.5"));
}

TEST_CASE("io: a PLY count the rest of the file cannot hold is refused before any allocation",
          "[io][errors][fuzz]") {
    const fs::path ply = kRegressions / "ply/count_beyond_bytes.ply";
    REQUIRE_DATA_ERROR(readPly(ply.string()),
                       Contains(ply.string()) && Contains("declares 4,000 'vertex' items") &&
                           Contains("hold at most 2") && Contains("header is wrong"));
}

TEST_CASE("io: an empty .bin and a PCD header PCL would crash on are typed errors",
          "[io][errors][fuzz]") {
    const fs::path kScratch = test::scratchDir("io_parser_bytes");
    const fs::path bin = kRegressions / "kitti_bin/empty_file.bin";
    REQUIRE_DATA_ERROR(readScanFile(bin.string()),
                       Contains(bin.string()) && Contains("empty scan (0 points)"));
    // Found by fuzz_pcd: without a VERSION line PCL 1.13 reads the file as PCD v0.6 and reads
    // through a null pointer (the ASCII one also has a non-ASCII header byte, refused first);
    // NUL bytes in the header let PCL see other numbers than the checks do.
    test::writeText(kScratch / "no_version.pcd",
                    "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
    REQUIRE_DATA_ERROR(
        readScanFile((kScratch / "no_version.pcd").string()),
        Contains("the PCD header has no VERSION line") && Contains("expected 'VERSION 0.7'"));
    for (const char* name :
         {"no_version_line_ascii.pcd", "no_version_line_binary.pcd", "header_with_nul_bytes.pcd"}) {
        const fs::path pcd = kRegressions / "pcd" / name;
        REQUIRE_DATA_ERROR(readScanFile(pcd.string()),
                           Contains(pcd.string()) && Contains("not printable ASCII"));
    }
    test::writeText(kScratch / "no_width.pcd",
                    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nHEIGHT "
                    "1\nDATA ascii\n1 2 3\n");
    REQUIRE_DATA_ERROR(readScanFile((kScratch / "no_width.pcd").string()),
                       Contains("the PCD header has no WIDTH line"));
    test::writeText(
        kScratch / "many_points.pcd",
        "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4000000000\nDATA binary\n");
    REQUIRE_DATA_ERROR(readScanFile((kScratch / "many_points.pcd").string()),
                       Contains("declares 4,000,000,000 points but the 0 bytes of binary data") &&
                           Contains("hold at most 0"));
}

TEST_CASE("io: headers of a great many properties or fields are refused quickly",
          "[io][errors][badinput]") {
    const fs::path kScratch = test::scratchDir("io_many_properties");
    // Each property name was compared with every earlier one: 2 million took hours.
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n";
    for (int i = 0; i < 200000; ++i) ply += "property float p" + std::to_string(i) + "\n";
    ply += "end_header\n" + std::string(8, '\0');
    const auto start = std::chrono::steady_clock::now();
    REQUIRE_DATA_ERROR(parsePlyScan(ply, "many.ply"),
                       Contains("many.ply") && Contains("truncated or its header is wrong"));
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
    // PCL's PCD reader is quadratic in the fields itself: more than 1,024 are refused first.
    std::string names, fours, types;
    for (int i = 0; i < 1025; ++i) {
        names += " f" + std::to_string(i);
        fours += " 4";
        types += " F";
    }
    test::writeText(kScratch / "many_fields.pcd",
                    "VERSION 0.7\nFIELDS" + names + "\nSIZE" + fours + "\nTYPE" + types +
                        "\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n" +
                        std::string(4100, '\0'));
    REQUIRE_DATA_ERROR(
        readScanFile((kScratch / "many_fields.pcd").string()),
        Contains("many_fields.pcd: the PCD header has 1,025 FIELDS") && Contains("at most 1,024"));
}
