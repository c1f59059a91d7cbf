#pragma once
// A ROS 1 bag of scans: one sensor_msgs/PointCloud2 message per scan on one topic, in one of
// the drivers' field layouts (point_layout.hpp), written with Debian's rosbag_storage. The bag
// appears at its path only when commit() succeeds (it grows as path + ".tmp"), so an
// interrupted writer never leaves a truncated bag behind. BagSource reads back exactly this.

#include <memory>
#include <string>

#include "core/scan.hpp"
#include "io/point_layout.hpp"

namespace lidarmesh {

class BagWriter {
public:
    // DataError naming the file if it cannot be created.
    BagWriter(std::string path, std::string topic, PointLayout layout,
              std::string frame_id = "lidar");
    BagWriter(const BagWriter&) = delete;
    BagWriter& operator=(const BagWriter&) = delete;
    // Removes the temporary bag if commit() was not reached.
    ~BagWriter();

    // One message, stamped (header and bag time) scan.stamp; its per-point times become the
    // layout's time field. DataError if the layout carries times and the scan has none.
    void write(const Scan& scan);
    // Closes the bag (writing its index) and renames it into place.
    void commit();

    std::size_t messages() const { return messages_; }

private:
    struct Bag;
    std::string path_, tmp_path_, topic_, frame_id_;
    PointLayout layout_;
    std::unique_ptr<Bag> bag_;
    std::size_t messages_ = 0;
    bool committed_ = false;
};

}  // namespace lidarmesh
