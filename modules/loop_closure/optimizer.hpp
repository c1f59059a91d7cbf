#pragma once
// Stage `loop_closure.optimizer`: moves the pose graph's nodes to agree best with its edges.

#include "core/registry.hpp"
#include "loop_closure/pose_graph.hpp"

namespace lidarmesh {

struct OptimizerReport {
    int iterations = 0;
    double initial_cost = 0.0, final_cost = 0.0;
};

class PoseGraphOptimizer {
public:
    virtual ~PoseGraphOptimizer() = default;
    // Updates graph.nodes in place; node 0 stays where it is.
    virtual OptimizerReport optimize(PoseGraph& graph) const = 0;
};

Registry<PoseGraphOptimizer>& poseGraphOptimizerRegistry();

}  // namespace lidarmesh
