#include "registration/solver_trace.hpp"

namespace lidarmesh {

SolverIteration& SolverTrace::begin(const Correspondences& pairs, std::size_t source_points) {
    SolverIteration it;
    it.pairs = pairs.size();
    const bool first = iterations.empty();
    if (first) previous_slot_.assign(source_points, -1);
    std::vector<int> slot(source_points, -1);
    const double moved2 = kMovedTarget * kMovedTarget;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const int s = pairs.source[k];
        slot[s] = static_cast<int>(k);
        if (first) continue;
        const int before = previous_slot_[s];
        if (before < 0) {
            ++it.added;
            continue;
        }
        ++it.kept;
        if ((pairs.target[k] - previous_target_[before]).squaredNorm() > moved2) ++it.moved;
    }
    if (!first) it.dropped = previous_target_.size() - it.kept;
    previous_slot_ = std::move(slot);
    previous_target_ = pairs.target;
    iterations.push_back(it);
    return iterations.back();
}

}  // namespace lidarmesh
