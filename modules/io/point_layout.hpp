#pragma once
// The sensor_msgs/PointCloud2 field layouts of the common LiDAR drivers, as lidarmesh writes
// them (BagWriter) and recognises them by field name (BagSource). Per-point times are relative
// to the message's header stamp, except Hesai's, which are absolute:
//
//   velodyne  x y z intensity float32, ring uint16, time float32 [s]        (velodyne_pointcloud)
//   ouster    x y z intensity float32, t uint32 [ns], reflectivity ring ambient uint16,
//             range uint32 [mm]                                           (ouster_ros)
//   hesai     x y z intensity float32, timestamp float64 [s, absolute], ring uint16
//   livox     x y z intensity float32, tag line uint8, offset_time uint32 [ns]
//   xyzi      x y z intensity float32, no times

#include <string>
#include <vector>

namespace lidarmesh {

enum class PointLayout { velodyne, ouster, hesai, livox, xyzi };

// "velodyne", "ouster", "hesai", "livox", "xyzi", in that order.
const std::vector<std::string>& pointLayoutNames();
std::string toString(PointLayout layout);
// ConfigError naming `name` and the valid layouts if it is none of them.
PointLayout parsePointLayout(const std::string& name);
// False for xyzi.
bool hasPointTimes(PointLayout layout);

}  // namespace lidarmesh
