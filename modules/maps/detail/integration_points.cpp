#include "maps/detail/integration_points.hpp"

#include <tuple>

#include "core/voxel_hash.hpp"

namespace lidarmesh::maps_detail {

void IntegrationPoints::select(const Scan& scan, const SE3& pose, double max_range, double voxel,
                               bool with_normals) {
    const bool normals = with_normals && scan.hasNormals();
    const double range2 = max_range * max_range;
    auto inRange = [&](const Eigen::Vector3d& p) {
        return max_range <= 0.0 || (p - scan.origin).squaredNorm() <= range2;
    };
    points_.clear();
    normals_.clear();
    if (voxel <= 0.0) {
        for (std::size_t i = 0; i < scan.size(); ++i) {
            if (!inRange(scan.points[i])) continue;
            points_.push_back(pose * scan.points[i]);
            if (normals) normals_.push_back(pose.rotation() * scan.normals[i]);
        }
        return;
    }
    for (const Voxel& v : voxels_) table_.erase(v);
    voxels_.clear();
    sums_.clear();
    normal_sums_.clear();
    counts_.clear();
    const double inverse = 1.0 / voxel;
    // Consecutive points of a sweep often share a voxel: the last one is kept at hand.
    Voxel last_voxel(0, 0, 0);
    std::uint32_t last = VoxelTable::kNone;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const Eigen::Vector3d& p = scan.points[i];
        if (!inRange(p)) continue;
        const Voxel v = voxelOfScaled(p, inverse);
        std::uint32_t k = last;
        if (last == VoxelTable::kNone || v != last_voxel) {
            bool inserted = false;
            std::tie(k, inserted) = table_.insert(v, static_cast<std::uint32_t>(voxels_.size()));
            if (inserted) {
                voxels_.push_back(v);
                sums_.push_back(Eigen::Vector3d::Zero());
                normal_sums_.push_back(Eigen::Vector3d::Zero());
                counts_.push_back(0);
            }
            last_voxel = v;
            last = k;
        }
        sums_[k] += p;
        if (normals) normal_sums_[k] += scan.normals[i];
        ++counts_[k];
    }
    points_.resize(voxels_.size());
    if (normals) normals_.resize(voxels_.size());
    for (std::size_t k = 0; k < voxels_.size(); ++k) {
        points_[k] = pose * Eigen::Vector3d(sums_[k] / counts_[k]);
        if (!normals) continue;
        const double length = normal_sums_[k].norm();
        const Eigen::Vector3d n =
            length > 0.0 ? Eigen::Vector3d(normal_sums_[k] / length) : Eigen::Vector3d::Zero();
        normals_[k] = pose.rotation() * n;
    }
}

}  // namespace lidarmesh::maps_detail
