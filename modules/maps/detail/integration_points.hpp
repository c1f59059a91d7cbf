#pragma once
// The rays a scan casts into the TSDF of map: {type: tsdf_blocks}, in the world frame: its
// points within max_range of the sensor and, with voxel > 0, one ray per voxel of the scan to
// the voxel's mean point (with the normalised mean normal), as voxblox's merged integrator
// bundles the rays that end in one voxel (Oleynikova et al., IROS 2017): they would update
// the same samples.
//
// The same points in the same order as cropRange then voxelDownsample (scan_filters.hpp), bit
// for bit, without copying the scan's other per-point fields, and into buffers kept from scan
// to scan: on the main thread the two filters and their fresh buffers took 9 % of the CPU of
// a realtime.yaml run, their page faults a third of that.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/voxel_table.hpp"

namespace lidarmesh::maps_detail {

class IntegrationPoints {
public:
    // max_range 0: every point; voxel 0: every point its own ray. Normals are selected when
    // `with_normals` and the scan has them.
    void select(const Scan& scan, const SE3& pose, double max_range, double voxel,
                bool with_normals);

    const std::vector<Eigen::Vector3d>& points() const { return points_; }
    const std::vector<Eigen::Vector3d>& normals() const { return normals_; }  // or empty

private:
    std::vector<Eigen::Vector3d> points_, normals_;
    // The voxels of the last scan, their sums and counts.
    VoxelTable table_{1 << 15};
    std::vector<Voxel> voxels_;
    std::vector<Eigen::Vector3d> sums_, normal_sums_;
    std::vector<int> counts_;
};

}  // namespace lidarmesh::maps_detail
