#include "association/voxel_hash_association.hpp"

#include "association/parallel_collect.hpp"

namespace lidarmesh {

void VoxelHashAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                     const Eigen::Vector3d&, Correspondences& out) const {
    out.clear();
    if (!voxels_ || voxels_->empty()) return;
    const VoxelHashMap& map = *voxels_;
    parallelCollect(points.size(), out, [&](std::size_t i, Correspondences& local) {
        VoxelHashMap::Neighbor n;
        if (!map.nearest(points[i], config_.max_distance, n)) return;
        local.add(static_cast<int>(i), n.point, n.normal);
    });
}

}  // namespace lidarmesh
