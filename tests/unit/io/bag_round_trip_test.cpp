// BagWriter -> BagSource: each driver layout gives back the scan it was given (float32 points,
// intensities, per-point times to the layout's resolution, the stamp), and a driver that
// stamps the sweep's end gets its times made relative to the sweep start.
#include <cstring>
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/bag_source.hpp"
#include "io/bag_writer.hpp"
#include "io/detail/point_cloud2.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

constexpr double kStamp = 1702000000.25;  // a real recording's epoch stamp

Scan stampedScan(std::size_t n, bool times) {
    Scan scan = test::helixScan(n, times);
    scan.stamp = kStamp;
    return scan;
}

// Writes `scans` in `layout` to dir/name.bag, topic /points.
fs::path writeBag(const fs::path& dir, const std::string& name, PointLayout layout,
                  const std::vector<Scan>& scans) {
    const fs::path path = dir / (name + ".bag");
    BagWriter writer(path.string(), "/points", layout);
    for (const Scan& s : scans) writer.write(s);
    writer.commit();
    return path;
}

}  // namespace

TEST_CASE("io: every bag layout round-trips points, intensities, times and stamps",
          "[io][bag][roundtrip]") {
    const fs::path dir = test::scratchDir("io_bag_round_trip");
    for (const std::string& name : pointLayoutNames()) {
        const PointLayout layout = parsePointLayout(name);
        INFO(name);
        const Scan scan = stampedScan(500, hasPointTimes(layout));
        Scan second = stampedScan(20, hasPointTimes(layout));
        second.stamp += 0.1;
        const fs::path bag = writeBag(dir, name, layout, {scan, second});
        CHECK_FALSE(fs::exists(bag.string() + ".tmp"));

        const auto source = openScanSource(bag.string(), "", "", "/points");
        REQUIRE(source->size() == 2);
        CHECK_THAT(source->description(), Catch::Contains("topic /points (2 frames"));
        const Frame frame = source->read(0);
        const Scan& back = frame.scan;
        CHECK_THAT(frame.source, Catch::Contains("topic /points, message 0"));
        REQUIRE(back.size() == scan.size());
        CHECK(back.stamp == Approx(kStamp).margin(1e-6));
        CHECK(back.hasTimes() == hasPointTimes(layout));
        CHECK_FALSE(back.isOrganised());
        double worst_time = 0.0;
        for (std::size_t i = 0; i < back.size(); ++i) {
            REQUIRE(test::equalAsFloat(back.points[i], scan.points[i]));
            REQUIRE(back.intensities[i] == scan.intensities[i]);
            if (back.hasTimes()) {
                worst_time = std::max(worst_time, std::abs(back.times[i] - scan.times[i]));
            }
        }
        // float32 seconds, uint32 nanoseconds, or float64 epoch seconds (~2.4e-7 s at 1.7e9 s).
        CHECK(worst_time <= 3e-7);
        if (layout == PointLayout::velodyne) {
            for (std::size_t i = 0; i < back.size(); ++i) {
                REQUIRE(static_cast<float>(back.times[i]) == static_cast<float>(scan.times[i]));
            }
        }
        CHECK(source->read(1).scan.size() == 20);
        CHECK(source->read(1).scan.stamp == Approx(kStamp + 0.1).margin(1e-6));
    }
}

TEST_CASE("io: an organised scan is an organised cloud with NaN holes, and back",
          "[io][bag][roundtrip]") {
    Scan scan = test::helixScan(16);
    scan.width = 8;
    scan.height = 4;
    for (int i = 0; i < 16; ++i) scan.pixels.push_back(2 * i);
    const fs::path bag =
        writeBag(test::scratchDir("io_bag_organised"), "tof", PointLayout::xyzi, {scan});
    const Scan back = BagSource(bag.string(), "/points").read(0).scan;
    REQUIRE(back.size() == 16);
    CHECK(back.isOrganised());
    CHECK(back.width == 8);
    CHECK(back.height == 4);
    CHECK(back.pixels == scan.pixels);
    CHECK(back.non_finite_dropped == 16);  // the NaN pixels between
    CHECK(test::equalAsFloat(back.points[15], scan.points[15]));
}

TEST_CASE("io: times of a driver stamping the sweep's end start at 0, the stamp with them",
          "[io][bag]") {
    Scan scan = stampedScan(100, true);
    sensor_msgs::PointCloud2 msg =
        io_detail::encodePointCloud2(scan, PointLayout::velodyne, "velodyne", "test");
    // Velodyne's driver with the last packet's stamp: times in [-0.1, 0].
    for (std::size_t i = 0; i < 100; ++i) {
        const float t = static_cast<float>(scan.times[i] - 0.1);
        std::memcpy(msg.data.data() + i * msg.point_step + 24, &t, sizeof t);
    }
    const Scan back = io_detail::decodePointCloud2(msg, "test");
    CHECK(back.times.front() == 0.0);
    CHECK(back.times.back() == Approx(scan.times.back()).margin(1e-7));
    CHECK(back.stamp == Approx(kStamp - 0.1).margin(1e-6));
}
