#pragma once
// The scans of a mesh map's sliding window and the cloud a mesher gets from them. Scans are
// shared immutable objects, so a background re-meshing job holds its snapshot of the window
// without copying points.
//
// A window scan is kept as the mesher will use it, not as it came: with `voxel` > 0, one
// entry per voxel of the scan (the voxel's mean point, its summed normal and its point
// count), so that windowCloud() can still voxelise the whole window exactly as if it had all
// points (the union of per-scan sums is the sum over the union); and in float32, relative to
// the scan's own sensor centre (within 4 um at 50 m, the meshing range). On the simulated
// city, 30 scans took 151 MB as world-frame float64 points and normals and take ~6x less.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/point_cloud.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"

namespace lidarmesh::maps_detail {

struct WindowScan {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // sensor centre, world frame
    std::vector<Eigen::Vector3f> points;       // mean point of each entry, world frame - origin
    std::vector<Eigen::Vector3f> normal_sums;  // world frame; empty when the scan had none
    std::vector<std::uint32_t> counts;         // points an entry stands for; empty: one each

    // `scan` moved to the world by `pose`, voxelised with `voxel` (0: every point its own
    // entry); with `only_with_normals`, points without a valid normal are left out (a mesher
    // that needs normals ignores them anyway).
    static std::shared_ptr<const WindowScan> from(const Scan& scan, const SE3& pose,
                                                  bool only_with_normals, double voxel);
    std::size_t size() const { return points.size(); }
    std::uint32_t count(std::size_t i) const { return counts.empty() ? 1u : counts[i]; }
    Eigen::Vector3d point(std::size_t i) const { return origin + points[i].cast<double>(); }
    std::size_t memoryBytes() const {
        return points.size() * sizeof(Eigen::Vector3f) +
               normal_sums.size() * sizeof(Eigen::Vector3f) + counts.size() * sizeof(std::uint32_t);
    }
};

using WindowSnapshot = std::vector<std::shared_ptr<const WindowScan>>;

// All points of the snapshot; with voxel > 0 (the voxel its scans were made with) one point
// per voxel of the window (the mean point and the normalised mean normal of the voxel's
// points), in a deterministic order (the order in which voxels are first seen).
PointCloud windowCloud(const WindowSnapshot& scans, double voxel);

// Per vertex, the distance to the nearest sensor centre of the snapshot: how close the window
// came to the surface there (the mesh_window fuser prefers the nearer view).
std::vector<double> viewDistances(const std::vector<Eigen::Vector3d>& vertices,
                                  const WindowSnapshot& scans);

}  // namespace lidarmesh::maps_detail
