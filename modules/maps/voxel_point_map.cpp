#include "maps/voxel_point_map.hpp"

#include "core/checkpoint_archive.hpp"

namespace lidarmesh {

void VoxelPointMap::integrate(const Scan& scan, const SE3& pose) {
    std::vector<Eigen::Vector3d> points(scan.size());
    std::vector<Eigen::Vector3d> normals(scan.hasNormals() ? scan.size() : 0);
    for (std::size_t i = 0; i < scan.size(); ++i) points[i] = pose * scan.points[i];
    for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = pose.rotation() * scan.normals[i];
    voxels_->insert(points, normals);
    if (config_.max_range > 0.0) voxels_->removeFartherThan(pose * scan.origin, config_.max_range);
    ++version_;
}

void VoxelPointMap::save(CheckpointWriter& out) const {
    out.section("map.points");
    out.u64(version_);
    voxels_->save(out);
}

void VoxelPointMap::load(CheckpointReader& in) {
    in.section("map.points");
    version_ = in.u64();
    voxels_->load(in);
}

}  // namespace lidarmesh
