#include "loop_closure/loop_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh {

LoopEvaluation evaluateLoops(const LoopCloser& closer, const std::vector<SE3>& truth, double radius,
                             double min_separation) {
    LoopEvaluation e;
    const auto& kfs = closer.keyframes();
    std::vector<double> path(truth.size(), 0.0);
    for (std::size_t i = 1; i < truth.size(); ++i) {
        path[i] = path[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
    }
    auto truePair = [&](std::size_t q_frame, std::size_t c_frame) {
        if (q_frame >= truth.size() || c_frame >= truth.size()) return false;
        const double d = (truth[q_frame].translation() - truth[c_frame].translation()).norm();
        return d <= radius && std::abs(path[q_frame] - path[c_frame]) > min_separation;
    };
    std::vector<bool> has_revisit(kfs.size(), false), closed(kfs.size(), false);
    for (std::size_t q = 0; q < kfs.size(); ++q) {
        for (std::size_t c = 0; c < q && !has_revisit[q]; ++c) {
            has_revisit[q] = truePair(kfs[q].frame, kfs[c].frame);
        }
    }
    for (const LoopRecord& l : closer.loops()) {
        if (!l.verification.accepted) continue;
        ++e.accepted;
        if (!truePair(l.query_frame, l.candidate_frame)) continue;
        ++e.accepted_true;
        closed[l.query_keyframe] = true;
        const SE3 gt = truth[l.candidate_frame].inverse() * truth[l.query_frame];
        const SE3 err = gt.inverse() * l.verification.relative;
        e.max_translation_error = std::max(e.max_translation_error, err.translation().norm());
        e.max_rotation_error_deg = std::max(e.max_rotation_error_deg, err.angle() * 180.0 / M_PI);
    }
    for (std::size_t q = 0; q < kfs.size(); ++q) {
        if (!has_revisit[q]) continue;
        ++e.keyframes_with_revisit;
        if (closed[q]) ++e.keyframes_closed;
    }
    if (e.accepted > 0) e.precision = static_cast<double>(e.accepted_true) / e.accepted;
    if (e.keyframes_with_revisit > 0) {
        e.recall = static_cast<double>(e.keyframes_closed) / e.keyframes_with_revisit;
    }
    return e;
}

}  // namespace lidarmesh
