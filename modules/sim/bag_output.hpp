#pragma once
// A simulated sequence as a ROS 1 bag: DIR/drive.bag, one sensor_msgs/PointCloud2 a frame on
// one topic in one driver's field layout (io/point_layout.hpp), frame id "lidar", stamped with
// the frame times; DIR/poses.txt, the ground truth in the LiDAR frame (KITTI 3x4, one line a
// message, the first the identity), for `run --poses`.

#include <optional>

#include "io/bag_writer.hpp"
#include "sim/sequence_output.hpp"

namespace lidarmesh::sim {

inline constexpr const char* kBagName = "drive.bag";
inline constexpr const char* kBagPosesName = "poses.txt";

class BagOutput : public SequenceOutput {
public:
    // A drive.bag in `dir` that no simulation wrote (no simulation.yaml beside it) is a
    // DataError; an earlier simulation's is replaced when the new bag is complete.
    BagOutput(const std::string& dir, const SE3& world_to_output, const OutputOptions& options);

    void writeScan(std::size_t index, const Scan& scan) override;
    // poses.txt, then the bag is closed and moved into place.
    void writePoses(const Trajectory& world_poses) override;

private:
    std::optional<BagWriter> bag_;
};

}  // namespace lidarmesh::sim
