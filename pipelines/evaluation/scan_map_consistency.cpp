#include "pipelines/evaluation/scan_map_consistency.hpp"

#include "core/error.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh {

ConsistencyMetrics evaluateScanMapConsistency(const ScanMapConsistencyOptions& o) {
    const auto source = openScanSource(o.data, o.sequence, "", o.topic);
    const std::size_t end = o.frames.end.value_or(source->size());
    if (o.frames.first >= source->size() || end > source->size()) {
        throw ConfigError("--frames " + std::to_string(o.frames.first) + ":" + std::to_string(end) +
                          " is outside " + source->description() +
                          "; valid: 0:" + std::to_string(source->size()));
    }
    const std::size_t frames = end - o.frames.first;
    // pose(i) for frame first + i.
    Trajectory poses;
    if (!o.poses.empty()) {
        poses = readPoses(o.poses);
        if (poses.poses.size() != frames) {
            throw DataError(o.poses + ": " + std::to_string(poses.poses.size()) +
                            " poses for the " + std::to_string(frames) + " frames " +
                            std::to_string(o.frames.first) + ":" + std::to_string(end) + " of " +
                            source->description() + "; expected one pose per frame");
        }
    } else if (const auto& gt = source->groundTruth()) {
        for (std::size_t i = o.frames.first; i < end; ++i) poses.poses.push_back(gt->poses[i]);
    } else {
        throw DataError(source->description() +
                        " has no poses to build a map from: give --poses FILE (a run's "
                        "poses.txt, or LiDAR-frame KITTI 3x4 / TUM poses, one per frame)");
    }
    std::vector<Eigen::Vector3d> map;
    const double range2 = o.config.max_range * o.config.max_range;
    for (std::size_t i = 0; i < frames; i += static_cast<std::size_t>(o.config.every)) {
        const Scan scan = source->read(o.frames.first + i).scan;
        const SE3& pose = poses.poses[i];
        for (const Eigen::Vector3d& p : scan.points) {
            if (o.config.max_range > 0.0 && (p - scan.origin).squaredNorm() > range2) continue;
            map.push_back(pose * p);
        }
    }
    return evaluateConsistency(map, o.config);
}

}  // namespace lidarmesh
