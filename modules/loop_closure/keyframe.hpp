#pragma once
// A keyframe of the loop closure: one scan kept every few metres of travel, with its pose in
// the pose graph and what the detector and the verifier need of it.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/se3.hpp"
#include "loop_closure/scan_context.hpp"

namespace lidarmesh {

struct Keyframe {
    std::size_t id = 0;      // 0, 1, ... in the order of travel
    std::size_t frame = 0;   // the pipeline's frame index
    double travelled = 0.0;  // metres driven from the first frame (odometry)
    SE3 pose;                // sensor to world: the pose graph's current estimate
    // The scan as the map integrates it (sensor frame, float), for rebuilding the map at
    // corrected poses; and voxel-downsampled for the verifier. Normals zero when unknown.
    std::vector<Eigen::Vector3f> points, normals;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the scan's sensor centre
    std::vector<Eigen::Vector3d> coarse_points, coarse_normals;
    ScanContext descriptor;
};

}  // namespace lidarmesh
