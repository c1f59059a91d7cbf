#include "association/point_map_association.hpp"

#include "association/parallel_collect.hpp"

namespace lidarmesh {

void PointMapAssociation::setTarget(const RegistrationTarget& target) {
    const bool flat = target.has(TargetKind::Points) || !target.voxels;
    const std::shared_ptr<const void> source =
        flat ? std::shared_ptr<const void>(target.points) : std::shared_ptr<const void>(target.voxels);
    const bool same_source = !source_.owner_before(source) && !source.owner_before(source_);
    if (cloud_ && source && same_source && target.version == version_) return;
    cloud_ = flat ? target.points : std::make_shared<const PointCloud>(target.voxels->toCloud());
    source_ = source;
    version_ = target.version;
    tree_ = cloud_ && !cloud_->empty() ? std::make_unique<KdTree3d>(cloud_->points) : nullptr;
}

void PointMapAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                    const Eigen::Vector3d&, Correspondences& out) const {
    out.clear();
    if (!tree_) return;
    const double gate2 = config_.max_distance * config_.max_distance;
    const bool with_normals = cloud_->hasNormals();
    parallelCollect(points.size(), out, [&](std::size_t i, Correspondences& local) {
        std::size_t j = 0;
        double d2 = 0.0;
        if (!tree_->nearest(points[i], j, d2) || d2 > gate2) return;
        local.add(static_cast<int>(i), cloud_->points[j],
                  with_normals ? cloud_->normals[j] : Eigen::Vector3d::Zero());
    });
}

}  // namespace lidarmesh
