#pragma once
// loop_closure.verifier: {type: icp} - the candidate's neighbourhood (the coarse scans of the
// keyframes within `neighbours` of it, at their current poses, merged in its frame and
// voxel-downsampled again) as a point map, and the query keyframe's coarse scan registered
// onto it with the project's own ICP (association point_map, point-to-plane, Huber, the
// Gauss-Newton solver of registration/gauss_newton.hpp), from the detector's yaw prior and no
// translation: first with a wide gate, then with `inlier_distance`. Accepted only when at
// least `min_inlier_ratio` of the query's points lie within `inlier_distance` of the
// neighbourhood, their point-to-plane RMS is at most `max_rmse`, and the measured relative pose
// is within `max_offset` + `max_offset_per_metre` x (metres driven between the two) of the
// graph's estimate: odometry drifts by a fraction of a percent, so a loop that would move the
// pose by more is an aliased place (the simulated city repeats its blocks). A candidate that
// the graph already puts farther from the query than that bound plus `max_distance` is
// rejected so ("offset") before any registration: the ICP starts at no translation.

#include "loop_closure/verifier.hpp"

namespace lidarmesh {

class IcpVerifier : public LoopVerifier {
public:
    struct Config : lidarmesh::Config<Config> {
        double voxel = 0.5;            // of the query and the neighbourhood [m]
        int neighbours = 5;            // keyframes on each side of the candidate
        double max_distance = 2.0;     // the first registration's gate [m]
        int max_iterations = 30;       // per registration
        double inlier_distance = 0.3;  // [m]
        double min_inlier_ratio = 0.5;
        double max_rmse = 0.1;    // [m]
        double max_offset = 3.0;  // [m]
        double max_offset_per_metre = 0.02;
        template <class V>
        void fields(V& v) {
            v("voxel", voxel, "voxel of the query and neighbourhood clouds [m]");
            v("neighbours", neighbours, "keyframes on each side of the candidate in its cloud");
            v("max_distance", max_distance, "gate of the first, wide registration [m]");
            v("max_iterations", max_iterations, "Gauss-Newton iterations per registration");
            v("inlier_distance", inlier_distance,
              "gate of the second registration and inlier distance [m]");
            v("min_inlier_ratio", min_inlier_ratio, "share of query points that must be inliers");
            v("max_rmse", max_rmse, "largest point-to-plane RMS of the inliers [m]");
            v("max_offset", max_offset,
              "largest distance of the loop's pose from the graph's estimate [m], plus:");
            v("max_offset_per_metre", max_offset_per_metre,
              "... this much per metre driven between the two keyframes");
        }
        void validate(const ConfigNode& node) const {
            require(voxel > 0.0, node, "voxel", "> 0", voxel);
            require(neighbours >= 0, node, "neighbours", ">= 0", neighbours);
            require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
            require(max_iterations >= 1, node, "max_iterations", ">= 1", max_iterations);
            require(inlier_distance > 0.0, node, "inlier_distance", "> 0", inlier_distance);
            require(min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0, node, "min_inlier_ratio",
                    "in [0, 1]", min_inlier_ratio);
            require(max_rmse > 0.0, node, "max_rmse", "> 0", max_rmse);
            require(max_offset >= 0.0, node, "max_offset", ">= 0", max_offset);
            require(max_offset_per_metre >= 0.0, node, "max_offset_per_metre", ">= 0",
                    max_offset_per_metre);
        }
    };
    explicit IcpVerifier(const Config& config) : config_(config) {}

    LoopVerification verify(const std::vector<Keyframe>& keyframes,
                            const LoopCandidate& loop) const override;
    double voxel() const override { return config_.voxel; }

private:
    Config config_;
};

}  // namespace lidarmesh
