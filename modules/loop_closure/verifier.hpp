#pragma once
// Stage `loop_closure.verifier`: geometric verification of a proposed loop. It measures the
// query keyframe's pose relative to the candidate's by registration and says whether the two
// scans really show the same place.

#include <string>
#include <vector>

#include "core/registry.hpp"
#include "loop_closure/detector.hpp"
#include "loop_closure/keyframe.hpp"

namespace lidarmesh {

struct LoopVerification {
    bool accepted = false;
    // "accepted", or why not: "registration" (too few pairs), "inliers", "residual", "offset".
    std::string reason;
    SE3 relative;               // the query's pose in the candidate's frame, T_c^-1 T_q
    double inlier_ratio = 0.0;  // share of the query's points near the candidate's surface
    double rmse = 0.0;          // of the inliers' point-to-plane distances [m]
    double offset = 0.0;        // how far `relative` is from the graph's current estimate [m]
    int iterations = 0;
};

class LoopVerifier {
public:
    virtual ~LoopVerifier() = default;
    // `keyframes` hold the current pose estimates; `loop.query` is keyframes.back().
    virtual LoopVerification verify(const std::vector<Keyframe>& keyframes,
                                    const LoopCandidate& loop) const = 0;
    // The voxel the keyframes' coarse clouds are kept at for verify() [m].
    virtual double voxel() const = 0;
};

Registry<LoopVerifier>& loopVerifierRegistry();

// The rotation that levels a sensor pose: R = Rz(heading) * tilt(R); returns tilt(R), so that
// tilt * p is p in a gravity-aligned frame with the sensor's heading.
Eigen::Matrix3d tiltOf(const Eigen::Matrix3d& rotation);

}  // namespace lidarmesh
