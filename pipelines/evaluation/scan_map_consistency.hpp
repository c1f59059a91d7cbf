#pragma once
// `lidarmesh evaluate consistency`: the map consistency (eval/map_consistency.hpp) of the map a
// trajectory builds from a sequence's scans - ground-truth free, so methods can be ranked on
// recordings without ground truth.

#include <string>

#include "eval/map_consistency.hpp"
#include "pipelines/odometry/run_sequence.hpp"

namespace lidarmesh {

struct ScanMapConsistencyOptions {
    std::string data, sequence;
    std::string topic;  // the PointCloud2 topic of a ROS bag
    // LiDAR-frame poses of the frames, one per frame of `frames` (a run's poses.txt, KITTI 3x4
    // or TUM); empty: the data's own ground truth.
    std::string poses;
    FrameRange frames;
    ConsistencyConfig config;
};

// DataError if there are no poses (none given, and the data has no ground truth) or their
// count does not match the frames; ConfigError for a frame range outside the data.
ConsistencyMetrics evaluateScanMapConsistency(const ScanMapConsistencyOptions& options);

}  // namespace lidarmesh
