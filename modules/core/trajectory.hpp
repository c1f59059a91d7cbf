#pragma once
// A sequence of poses (sensor to world), one per frame, with optional timestamps.

#include <cstddef>
#include <vector>

#include "core/se3.hpp"

namespace lidarmesh {

struct Trajectory {
    std::vector<SE3> poses;
    std::vector<double> stamps;  // empty, or one per pose, seconds

    std::size_t size() const { return poses.size(); }
    bool empty() const { return poses.empty(); }
    // Cumulative path length at each pose, metres (the KITTI devkit's trajectoryDistances).
    std::vector<double> distances() const;
};

}  // namespace lidarmesh
