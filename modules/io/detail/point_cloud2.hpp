#pragma once
// Scans as sensor_msgs/PointCloud2 messages in the layouts of point_layout.hpp, and back.
// Only bag_writer.cpp, bag_source.cpp and tests include this: it pulls in the ROS headers.

#include <cstdint>
#include <string>
#include <vector>

#include <sensor_msgs/PointCloud2.h>

#include "core/scan.hpp"
#include "io/point_layout.hpp"

namespace lidarmesh::io_detail {

// The message of `scan` in `layout`, header stamp scan.stamp (rounded to the nanosecond).
// An organised scan becomes a width x height cloud with NaN points at the pixels it has no
// point for; any other scan one row. The ring fields are 0 (a Scan has no beam index).
// DataError naming `where` if the layout carries times and the scan has none.
sensor_msgs::PointCloud2 encodePointCloud2(const Scan& scan, PointLayout layout,
                                           const std::string& frame_id, const std::string& where);

// What decodePointCloud2 found in the message's fields.
struct CloudFields {
    std::string time_field;  // "time", "t", "offset_time", "timestamp", or "" (no times)
    bool intensity = false;
    // e.g. "x y z intensity ring time (velodyne: time float32 seconds)"
    std::string description;
};

// The scan of `msg`: stamp from the header, per-point times by field name (time: seconds,
// t and offset_time: uint32 nanoseconds, all relative to the stamp; timestamp: float64
// absolute seconds), each made relative to the sweep start: if any is negative (a driver
// stamping the sweep's end), the times are shifted to start at 0 and the stamp with them.
// A cloud of more than one row is organised (Scan::pixels). Points with NaN / Inf coordinates
// are left out (Scan::non_finite_dropped). DataError prefixed with `where` (the bag, topic and
// message) for a cloud without x, y or z, an unsupported datatype, big-endian data, or data
// shorter than its header says.
Scan decodePointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& where,
                       CloudFields* fields = nullptr);

// The message serialised in `bytes` (as a bag stores it), each length checked against the
// bytes before ROS's deserialiser allocates it. DataError prefixed with `where` if one runs
// past the end.
sensor_msgs::PointCloud2 deserializePointCloud2(std::vector<std::uint8_t>& bytes,
                                                const std::string& where);

}  // namespace lidarmesh::io_detail
