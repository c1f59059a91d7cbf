#pragma once
// Accepted loops against the ground truth: a true revisit of keyframe q is an earlier keyframe
// c within `radius` of it by the true poses, driven more than `min_separation` metres before
// (by the true path). Precision: the share of accepted loops that join such a pair; recall:
// the share of keyframes that have a true revisit for which a true loop was accepted.

#include <cstddef>
#include <vector>

#include "core/se3.hpp"
#include "loop_closure/loop_closer.hpp"

namespace lidarmesh {

struct LoopEvaluation {
    std::size_t keyframes_with_revisit = 0;  // recall's denominator
    std::size_t keyframes_closed = 0;        // ... of which with a true accepted loop
    std::size_t accepted = 0, accepted_true = 0;
    double precision = 1.0, recall = 0.0;  // precision 1 with none accepted
    // Of the true accepted loops: the largest error of the measured relative pose [m, deg].
    double max_translation_error = 0.0, max_rotation_error_deg = 0.0;
};

// `truth[i]` is frame i's true pose (the frames the loop closer saw).
LoopEvaluation evaluateLoops(const LoopCloser& closer, const std::vector<SE3>& truth,
                             double radius = 5.0, double min_separation = 100.0);

}  // namespace lidarmesh
