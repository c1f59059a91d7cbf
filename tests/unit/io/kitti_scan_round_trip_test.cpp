// writeKittiScan (the simulator's writer) -> KittiSequence reads back exactly what was written.
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/kitti_sequence.hpp"
#include "io/scan_file.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

// An organised 8 x 4 scan: every other pixel has a point.
Scan organisedScan() {
    Scan scan = test::helixScan(16, true);
    scan.width = 8;
    scan.height = 4;
    for (int i = 0; i < 16; ++i) scan.pixels.push_back(2 * i);
    return scan;
}

}  // namespace

TEST_CASE("io: writeKittiScan round-trips points, times and pixels", "[io][kitti][roundtrip]") {
    const fs::path seq = test::scratchDir("io_kitti_round_trip");
    const Scan organised = organisedScan();
    const Scan plain = test::helixScan(30);
    writeKittiScan(seq.string(), 0, organised);
    writeKittiScan(seq.string(), 1, plain);
    CHECK(fs::exists(seq / "velodyne/000000.bin"));
    CHECK(fs::exists(seq / "timestamps/000000.bin"));
    CHECK(fs::exists(seq / "pixels/000000.bin"));
    CHECK(fs::exists(seq / "image_size.txt"));
    CHECK_FALSE(fs::exists(seq / "timestamps/000001.bin"));

    const auto source = openScanSource(seq.string());
    REQUIRE(source->size() == 2);
    CHECK_FALSE(source->groundTruth());

    const Scan back = source->read(0).scan;
    REQUIRE(back.size() == organised.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        CHECK(test::equalAsFloat(back.points[i], organised.points[i]));
        CHECK(back.intensities[i] == organised.intensities[i]);
        CHECK(static_cast<float>(back.times[i]) == static_cast<float>(organised.times[i]));
    }
    CHECK(back.pixels == organised.pixels);
    CHECK(back.width == 8);
    CHECK(back.height == 4);
    CHECK(back.isOrganised());
    CHECK(back.stamp == 0.0);

    const Frame second = source->read(1);
    CHECK(second.scan.size() == plain.size());
    CHECK_FALSE(second.scan.hasTimes());
    CHECK_FALSE(second.scan.isOrganised());
    CHECK(second.scan.stamp == Approx(0.1));
    CHECK(test::equalAsFloat(second.scan.points[29], plain.points[29]));
}

TEST_CASE("io: rewriting a frame without sidecars removes the stale ones", "[io][kitti]") {
    const fs::path seq = test::scratchDir("io_kitti_stale");
    writeKittiScan(seq.string(), 0, organisedScan());
    writeKittiScan(seq.string(), 0, test::helixScan(5));
    const Scan back = KittiSequence(seq.string(), "").read(0).scan;
    CHECK(back.size() == 5);
    CHECK(back.times.empty());
    CHECK(back.pixels.empty());
}

TEST_CASE("io: a scan of another image size than the sequence is refused", "[io][errors]") {
    const fs::path seq = test::scratchDir("io_kitti_image_size");
    writeKittiScan(seq.string(), 0, organisedScan());
    Scan other = organisedScan();
    other.width = 16;
    REQUIRE_DATA_ERROR(writeKittiScan(seq.string(), 1, other), Catch::Contains("image_size.txt") &&
                                                                   Catch::Contains("8 x 4") &&
                                                                   Catch::Contains("16 x 4"));
}

TEST_CASE("io: times.txt gives the frame stamps", "[io][kitti]") {
    const fs::path seq = test::scratchDir("io_kitti_times");
    for (int i = 0; i < 3; ++i) writeKittiScan(seq.string(), i, test::helixScan(4));
    test::writeText(seq / "times.txt", "0.000000e+00\n1.037359e-01\n2.073381e-01\n");
    const KittiSequence kitti(seq.string(), "07");
    CHECK(kitti.read(2).scan.stamp == 2.073381e-01);
    CHECK_THAT(kitti.description(), Catch::Contains("sequence 07 (3 frames)"));
}

TEST_CASE("io: writeKittiBin -> readKittiBin keeps float32 values", "[io][roundtrip]") {
    const fs::path bin = test::scratchDir("io_kitti_bin") / "scan.bin";
    Scan scan = test::helixScan(100);
    scan.intensities.clear();  // written as 0
    writeKittiBin(bin.string(), scan);
    CHECK(fs::file_size(bin) == 100 * 16);
    const Scan back = readScanFile(bin.string());
    REQUIRE(back.size() == 100);
    CHECK(test::equalAsFloat(back.points[42], scan.points[42]));
    CHECK(back.intensities[42] == 0.0f);
}
