#pragma once
// The scans of a mesh map's sliding window, in the world frame, and the cloud a mesher gets
// from them. Scans are shared immutable objects, so a background re-meshing job holds its
// snapshot of the window without copying points.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/point_cloud.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"

namespace lidarmesh::maps_detail {

struct WindowScan {
    std::vector<Eigen::Vector3d> points;               // world frame
    std::vector<Eigen::Vector3d> normals;              // world frame; empty when the scan had none
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // sensor centre, world frame

    // `scan` moved to the world by `pose`; with `only_with_normals`, points without a valid
    // normal are left out (a mesher that needs normals ignores them anyway).
    static std::shared_ptr<const WindowScan> from(const Scan& scan, const SE3& pose,
                                                  bool only_with_normals);
    std::size_t memoryBytes() const {
        return (points.size() + normals.size()) * sizeof(Eigen::Vector3d);
    }
};

using WindowSnapshot = std::vector<std::shared_ptr<const WindowScan>>;

// All points of the snapshot; with voxel > 0 one point per voxel (the mean point and the
// normalised mean normal of the voxel's points), in a deterministic order.
PointCloud windowCloud(const WindowSnapshot& scans, double voxel);

// Per vertex, the distance to the nearest sensor centre of the snapshot: how close the window
// came to the surface there (the mesh_window fuser prefers the nearer view).
std::vector<double> viewDistances(const std::vector<Eigen::Vector3d>& vertices,
                                  const WindowSnapshot& scans);

}  // namespace lidarmesh::maps_detail
