#pragma once
// Stage `loop_closure.detector`: place recognition over keyframes. Given a new keyframe and the
// earlier ones, it proposes the earlier keyframe most likely to show the same place, with a
// yaw prior for the verifier.

#include <memory>
#include <optional>
#include <vector>

#include "core/registry.hpp"
#include "loop_closure/keyframe.hpp"

namespace lidarmesh {

struct LoopCandidate {
    std::size_t query = 0, candidate = 0;  // keyframe ids
    double score = 1.0;                    // the detector's distance: lower is more alike
    double yaw = 0.0;                      // the query's heading relative to the candidate's [rad]
};

class LoopDetector {
public:
    virtual ~LoopDetector() = default;
    // Fills keyframe.descriptor from its points (gravity-aligned, sensor-centred).
    virtual void describe(Keyframe& keyframe, const std::vector<Eigen::Vector3d>& level) const = 0;
    // The best earlier keyframe of `keyframes` for keyframes.back(), if any passes the
    // detector's threshold; keyframes the detector excludes (the recent ones) are skipped.
    virtual std::optional<LoopCandidate> query(const std::vector<Keyframe>& keyframes) const = 0;
};

Registry<LoopDetector>& loopDetectorRegistry();

}  // namespace lidarmesh
