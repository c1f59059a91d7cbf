#pragma once
// One frame's ICP, iteration by iteration: what `lidarmesh run --icp-trace` writes to
// icp_trace.csv, to see why a registration dithers or loses its pairs. Each row compares the
// pairs of one iteration with those of the one before, source point by source point: a pair
// kept with a target that moved more than `kMovedTarget` is a pair that flipped (a ray that
// crossed onto another facet or surface, a nearest neighbour that changed).

#include <cstddef>
#include <vector>

#include "association/correspondences.hpp"

namespace lidarmesh {

struct SolverIteration {
    std::size_t pairs = 0;
    std::size_t kept = 0;     // sources paired in this and the previous iteration
    std::size_t moved = 0;    // of those, whose target moved more than kMovedTarget
    std::size_t added = 0;    // sources paired now, not before
    std::size_t dropped = 0;  // sources paired before, not now
    double cost = 0.0;        // sum of weighted squared residuals
    double rmse = 0.0;        // sqrt(cost / pairs)
    double step_m = 0.0;      // |translation| of the update
    double step_deg = 0.0;    // |rotation| of the update
};

struct SolverTrace {
    static constexpr double kMovedTarget = 0.01;  // metres
    std::vector<SolverIteration> iterations;

    // Fills the pair columns of a new iteration from `pairs` and remembers them.
    SolverIteration& begin(const Correspondences& pairs, std::size_t source_points);

private:
    std::vector<int> previous_slot_;  // per source point: its pair in the last iteration or -1
    std::vector<Eigen::Vector3d> previous_target_;
};

}  // namespace lidarmesh
