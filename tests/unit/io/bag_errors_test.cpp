// What a user meets with a bad bag: a missing or wrong --topic lists the bag's point cloud
// topics; a truncated bag, a message of another type, a cloud without x/y/z, an unsupported
// datatype or a cut message each give one error naming the bag, the topic and the message.
#include <filesystem>

#include <catch2/catch.hpp>

#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <boost/make_shared.hpp>

#include "io/bag_source.hpp"
#include "io/bag_writer.hpp"
#include "io/detail/point_cloud2.hpp"
#include "io/scan_source.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;
using Catch::Contains;

#define REQUIRE_CONFIG_ERROR(expr, matcher)              \
    do {                                                 \
        REQUIRE_THROWS_AS(expr, lidarmesh::ConfigError); \
        REQUIRE_THROWS_WITH(expr, matcher);              \
    } while (false)

namespace {

sensor_msgs::PointCloud2 cloud(std::size_t n, double stamp) {
    Scan scan = test::helixScan(n, true);
    scan.stamp = stamp;
    return io_detail::encodePointCloud2(scan, PointLayout::velodyne, "velodyne", "test");
}

// A bag of `messages` clouds on /points, and 2 on /os/points; `edit(i, msg)` may change
// cloud i of /points before it is written.
template <class Edit>
fs::path writeBag(const fs::path& path, int messages, Edit edit) {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    for (int i = 0; i < messages; ++i) {
        sensor_msgs::PointCloud2 msg = cloud(2000, 10.0 + 0.1 * i);
        edit(i, msg);
        bag.write("/points", msg.header.stamp, msg);
        if (i < 2) bag.write("/os/points", msg.header.stamp, msg);
    }
    bag.close();
    return path;
}

fs::path plainBag(const fs::path& path, int messages = 5) {
    return writeBag(path, messages, [](int, sensor_msgs::PointCloud2&) {});
}

}  // namespace

TEST_CASE("io: a bag without --topic, or with a wrong one, lists its point cloud topics",
          "[io][bag][errors]") {
    const fs::path bag = plainBag(test::scratchDir("io_bag_topics") / "drive.bag");
    // (Catch2's combined matchers keep references: each REQUIRE builds its own.)
    REQUIRE_CONFIG_ERROR(openScanSource(bag.string()), Contains(bag.string()) &&
                                                           Contains("--topic") &&
                                                           Contains("/points (5 messages)") &&
                                                           Contains("/os/points (2 messages)"));
    REQUIRE_CONFIG_ERROR(BagSource(bag.string(), "/velodyne_points"),
                         Contains("no topic '/velodyne_points'") &&
                             Contains("/points (5 messages)") &&
                             Contains("/os/points (2 messages)"));
    CHECK(BagSource(bag.string(), "/os/points").size() == 2);
    // --topic with a folder is a usage error, not silently ignored.
    REQUIRE_CONFIG_ERROR(openScanSource(bag.parent_path().string(), "", "", "/points"),
                         Contains("--topic /points"));
}

TEST_CASE("io: another message type on the topic names the message", "[io][bag][errors]") {
    const fs::path path = test::scratchDir("io_bag_type") / "mixed.bag";
    {
        rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
        for (int i = 0; i < 3; ++i) {
            const sensor_msgs::PointCloud2 msg = cloud(10, 10.0 + 0.1 * i);
            bag.write("/points", msg.header.stamp, msg);
        }
        // A second publisher of another type on /points: its own connection, as rosbag record
        // stores it (without a connection header rosbag files a message under the topic's
        // first connection).
        sensor_msgs::Imu imu;
        imu.header.stamp = ros::Time(10.35);
        const auto publisher = boost::make_shared<ros::M_string>();
        (*publisher)["type"] = ros::message_traits::datatype<sensor_msgs::Imu>();
        (*publisher)["md5sum"] = ros::message_traits::md5sum<sensor_msgs::Imu>();
        (*publisher)["message_definition"] = ros::message_traits::definition<sensor_msgs::Imu>();
        (*publisher)["callerid"] = "/imu_driver";
        bag.write("/points", imu.header.stamp, imu, publisher);
        bag.write("/imu", imu.header.stamp, imu);
    }
    REQUIRE_DATA_ERROR(BagSource(path.string(), "/points"),
                       Contains(path.string()) && Contains("topic /points, message 3") &&
                           Contains("sensor_msgs/Imu") && Contains("not sensor_msgs/PointCloud2"));
    // A topic of another type altogether: its first message, and where the clouds are.
    REQUIRE_DATA_ERROR(
        BagSource(path.string(), "/imu"),
        Contains("topic /imu, message 0") && Contains("point cloud topics: /points (4 messages)"));
}

TEST_CASE("io: a cloud without x, y or z, or of an unsupported type, names the message",
          "[io][bag][errors]") {
    const fs::path dir = test::scratchDir("io_bag_fields");
    const fs::path no_x = writeBag(dir / "no_x.bag", 3, [](int i, sensor_msgs::PointCloud2& m) {
        if (i == 1) m.fields[0].name = "range";
    });
    const BagSource source(no_x.string(), "/points");
    CHECK(source.read(0).scan.size() == 2000);
    REQUIRE_DATA_ERROR(source.read(1), Contains(no_x.string()) &&
                                           Contains("topic /points, message 1") &&
                                           Contains("no field 'x'") &&
                                           Contains("fields: range y z intensity ring time"));
    // The first message is checked when the bag is opened, before any run starts.
    const fs::path first = writeBag(dir / "first.bag", 2, [](int i, sensor_msgs::PointCloud2& m) {
        if (i == 0) m.fields[2].name = "height";
    });
    REQUIRE_DATA_ERROR(BagSource(first.string(), "/points"),
                       Contains("message 0") && Contains("no field 'z'"));

    const fs::path u16 = writeBag(dir / "u16.bag", 2, [](int i, sensor_msgs::PointCloud2& m) {
        if (i == 1) m.fields[5].datatype = sensor_msgs::PointField::UINT16;  // time
    });
    REQUIRE_DATA_ERROR(BagSource(u16.string(), "/points").read(1),
                       Contains("message 1") && Contains("field 'time' is uint16") &&
                           Contains("float32 or float64"));
    const fs::path bad_type = writeBag(
        dir / "type.bag", 1, [](int, sensor_msgs::PointCloud2& m) { m.fields[1].datatype = 11; });
    REQUIRE_DATA_ERROR(BagSource(bad_type.string(), "/points"),
                       Contains("field 'y' has datatype 11") && Contains("valid: 1-8"));
    const fs::path short_data =
        writeBag(dir / "short.bag", 3, [](int i, sensor_msgs::PointCloud2& m) {
            if (i == 2) m.data.resize(m.data.size() / 2);
        });
    REQUIRE_DATA_ERROR(BagSource(short_data.string(), "/points").read(2),
                       Contains("message 2") && Contains("truncated message") &&
                           Contains("32,000 bytes") && Contains("64,000"));
}

TEST_CASE("io: a truncated bag names the topic and the message it cut", "[io][bag][errors]") {
    const fs::path dir = test::scratchDir("io_bag_truncated");
    const fs::path bag = plainBag(dir / "drive.bag", 6);
    const auto size = fs::file_size(bag);
    const auto cut = [&](const std::string& name, std::uintmax_t bytes) {
        const fs::path to = dir / name;
        fs::copy_file(bag, to);
        fs::resize_file(to, bytes);
        return to.string();
    };
    // Cut in the middle: the bag holds /points 0, /os/points 0, /points 1, /os/points 1, ...
    // (64 kB each), and half of it ends in the fourth.
    const std::string half = cut("half.bag", size / 2);
    REQUIRE_DATA_ERROR(BagSource(half, "/points"),
                       Contains(half) && Contains("truncated ROS 1 bag") &&
                           Contains("inside message 1 of topic /os/points") &&
                           Contains("topic /points: messages 0-1 complete") &&
                           Contains("rosbag reindex"));
    const std::string third = cut("third.bag", size / 3);
    REQUIRE_DATA_ERROR(BagSource(third, "/points"),
                       Contains("inside message 1 of topic /points") &&
                           Contains("topic /points: message 0 complete"));
    // Only the index is lost: every message is whole.
    const std::string index = cut("index.bag", size - 100);
    REQUIRE_DATA_ERROR(openScanSource(index, "", "", "/points"),
                       Contains("inside the bag's index") && Contains("messages 0-5 complete"));
    // Not a bag at all.
    test::writeText(dir / "notes.bag", "not a bag\n");
    REQUIRE_DATA_ERROR(BagSource((dir / "notes.bag").string(), "/points"),
                       Contains("not a ROS 1 bag"));
}

TEST_CASE("io: ground truth for a bag is one pose per message", "[io][bag][errors]") {
    const fs::path dir = test::scratchDir("io_bag_poses");
    const fs::path bag = plainBag(dir / "drive.bag", 3);
    std::string three, two;
    for (int i = 0; i < 3; ++i) (i < 2 ? two : three) += test::kittiPoseLine(0.5 * i);
    test::writeText(dir / "three.txt", two + three);
    test::writeText(dir / "two.txt", two);
    const BagSource source(bag.string(), "/points", (dir / "three.txt").string());
    REQUIRE(source.groundTruth());
    CHECK(source.groundTruth()->stamps[2] == Approx(10.2));  // the messages' times
    CHECK(source.read(2).ground_truth->translation().x() == Approx(1.0));
    REQUIRE_DATA_ERROR(BagSource(bag.string(), "/points", (dir / "two.txt").string()),
                       Contains("2 poses for 3 messages on topic /points"));
}
