#pragma once
// A sequence of scans on disk, read one frame at a time: a source lists its files when it is
// opened and reads a scan only when asked, so a 4,500-frame sequence is never in memory whole.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/trajectory.hpp"

namespace lidarmesh {

struct Frame {
    std::size_t index = 0;
    Scan scan;
    std::optional<SE3> ground_truth;  // LiDAR frame, when the source has ground truth
    std::string source;               // the scan file it was read from
};

class ScanSource {
public:
    virtual ~ScanSource() = default;

    virtual std::size_t size() const = 0;  // number of frames
    // Reads frame `index` (0 <= index < size(), else std::out_of_range) from disk; DataError
    // for a bad file. The built-in sources keep no state in read(), so frames may be read from
    // several threads at once (e.g. prefetching the next scan).
    virtual Frame read(std::size_t index) const = 0;
    // LiDAR-frame poses, one per frame, or nullopt.
    virtual const std::optional<Trajectory>& groundTruth() const = 0;
    // For logs, e.g. "KITTI /data/kitti sequence 00 (4541 frames)".
    virtual std::string description() const = 0;
};

// Detects the layout of `path`:
//   PATH.bag                     a ROS 1 bag; `topic` (its PointCloud2 topic) is required
//   PATH/sequences/NN/velodyne   KITTI odometry root; `sequence` (e.g. "00") is required
//   PATH/velodyne                one KITTI sequence folder
//   otherwise                    a folder of .bin / .ply / .pcd scans (FolderSource)
// `poses_file` (optional) gives ground truth: LiDAR-frame KITTI or TUM poses for a folder or a
// bag, camera-frame KITTI poses for a KITTI layout (replacing poses/NN.txt). DataError if
// `path` is neither a folder nor a bag, or holds no scans; ConfigError for a `topic` with
// anything but a bag.
std::unique_ptr<ScanSource> openScanSource(const std::string& path,
                                           const std::string& sequence = "",
                                           const std::string& poses_file = "",
                                           const std::string& topic = "");

}  // namespace lidarmesh
