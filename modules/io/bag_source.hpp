#pragma once
// The sensor_msgs/PointCloud2 messages of one topic of a ROS 1 bag as a sequence of scans, one
// frame per message in the bag's time order (Debian's rosbag_storage). The field layout is
// recognised by name (point_layout.hpp): x y z, intensity, and per-point times from `time`,
// `t`, `offset_time` or `timestamp`, relative to the sweep start as Scan::times are; the header
// stamp is the scan's stamp. Messages are read one at a time, when asked.

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "io/scan_source.hpp"

namespace lidarmesh {

class BagSource : public ScanSource {
public:
    // ConfigError listing the bag's PointCloud2 topics (with message counts) when `topic` is
    // empty or not in the bag. DataError naming the bag, topic and message index for a
    // truncated or unreadable bag, a message of another type on the topic, or a first message
    // without x, y and z. `poses_file`: LiDAR-frame KITTI or TUM poses, one per message
    // (stamps: the TUM file's, else the messages' receive times).
    BagSource(const std::string& path, const std::string& topic,
              const std::string& poses_file = "");
    ~BagSource() override;

    std::size_t size() const override;
    // DataError naming the bag, topic and message for a message that cannot be read or decoded.
    Frame read(std::size_t index) const override;
    const std::optional<Trajectory>& groundTruth() const override { return ground_truth_; }
    // e.g. "ROS bag drive.bag topic /points (100 frames; fields x y z intensity ring time
    // (velodyne: time, seconds since the stamp))"
    std::string description() const override;

private:
    struct Bag;
    std::string where(std::size_t index) const;

    std::string path_, topic_, poses_file_, fields_;
    std::unique_ptr<Bag> bag_;
    mutable std::mutex mutex_;  // rosbag::Bag reads through one file handle
    std::optional<Trajectory> ground_truth_;
};

}  // namespace lidarmesh
