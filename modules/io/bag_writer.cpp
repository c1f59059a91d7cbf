#include "io/bag_writer.hpp"

#include <algorithm>
#include <filesystem>

#include <rosbag/bag.h>

#include "core/error.hpp"
#include "io/detail/point_cloud2.hpp"

namespace lidarmesh {

struct BagWriter::Bag {
    rosbag::Bag bag;
};

BagWriter::BagWriter(std::string path, std::string topic, PointLayout layout, std::string frame_id)
    : path_(std::move(path)),
      tmp_path_(path_ + ".tmp"),
      topic_(std::move(topic)),
      frame_id_(std::move(frame_id)),
      layout_(layout),
      bag_(std::make_unique<Bag>()) {
    try {
        bag_->bag.open(tmp_path_, rosbag::bagmode::Write);
    } catch (const rosbag::BagException& e) {
        throw DataError(tmp_path_ + ": cannot create the bag: " + e.what());
    }
}

BagWriter::~BagWriter() {
    if (committed_) return;
    try {
        bag_->bag.close();
    } catch (...) {
    }
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);
}

void BagWriter::write(const Scan& scan) {
    const std::string where =
        path_ + ": topic " + topic_ + ", message " + std::to_string(messages_);
    const sensor_msgs::PointCloud2 msg =
        io_detail::encodePointCloud2(scan, layout_, frame_id_, where);
    try {
        // rosbag refuses a receive time of 0 (a simulation's first stamp): 1 ns then.
        bag_->bag.write(topic_, std::max(msg.header.stamp, ros::TIME_MIN), msg);
    } catch (const rosbag::BagException& e) {
        throw DataError(where + ": cannot write: " + e.what());
    }
    ++messages_;
}

void BagWriter::commit() {
    try {
        bag_->bag.close();
    } catch (const rosbag::BagException& e) {
        throw DataError(tmp_path_ + ": cannot close the bag: " + e.what());
    }
    std::error_code ec;
    std::filesystem::rename(tmp_path_, path_, ec);
    if (ec) throw DataError(path_ + ": cannot rename " + tmp_path_ + " to it: " + ec.message());
    committed_ = true;
}

}  // namespace lidarmesh
