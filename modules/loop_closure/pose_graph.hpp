#pragma once
// The pose graph: one node a keyframe (sensor to world), an edge a measured relative pose
// T_from^-1 T_to - odometry between consecutive keyframes, and verified loops.

#include <cstddef>
#include <vector>

#include "core/se3.hpp"

namespace lidarmesh {

struct PoseGraphEdge {
    std::size_t from = 0, to = 0;
    SE3 measured;       // T_from^-1 T_to
    bool loop = false;  // loop edges get the optimizer's robust loss
};

struct PoseGraph {
    std::vector<SE3> nodes;  // the current estimate; node 0 is held fixed
    std::vector<PoseGraphEdge> edges;
};

}  // namespace lidarmesh
