#include "maps/voxel_point_map.hpp"

namespace lidarmesh {

void VoxelPointMap::integrate(const Scan& scan, const SE3& pose) {
    if (version_ == 0) with_normals_ = scan.hasNormals();
    const auto cap = static_cast<std::size_t>(config_.max_points_per_voxel);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const Eigen::Vector3d p = pose * scan.points[i];
        Cell& cell = voxels_[voxelOf(p, config_.voxel_size)];
        if (cell.points.size() >= cap) continue;
        cell.points.push_back(p);
        if (with_normals_) {
            cell.normals.push_back(scan.hasNormals()
                                       ? Eigen::Vector3d(pose.rotation() * scan.normals[i])
                                       : Eigen::Vector3d::Zero());
        }
    }
    if (config_.max_range > 0.0) {
        const Eigen::Vector3d centre = pose * scan.origin;
        const double r2 = config_.max_range * config_.max_range;
        for (auto it = voxels_.begin(); it != voxels_.end();) {
            if ((it->second.points.front() - centre).squaredNorm() > r2) {
                it = voxels_.erase(it);
            } else {
                ++it;
            }
        }
    }
    // A new cloud object, so an association holding the previous one stays valid.
    auto cloud = std::make_shared<PointCloud>();
    std::size_t n = 0;
    for (const auto& [voxel, cell] : voxels_) n += cell.points.size();
    cloud->points.reserve(n);
    if (with_normals_) cloud->normals.reserve(n);
    for (const auto& [voxel, cell] : voxels_) {
        cloud->points.insert(cloud->points.end(), cell.points.begin(), cell.points.end());
        if (with_normals_) {
            cloud->normals.insert(cloud->normals.end(), cell.normals.begin(), cell.normals.end());
        }
    }
    cloud_ = std::move(cloud);
    ++version_;
}

std::size_t VoxelPointMap::memoryBytes() const {
    return cloud_->points.size() * sizeof(Eigen::Vector3d) +
           cloud_->normals.size() * sizeof(Eigen::Vector3d);
}

}  // namespace lidarmesh
