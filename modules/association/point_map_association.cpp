#include "association/point_map_association.hpp"

#include <limits>

#include <tbb/parallel_for.h>

#include "association/parallel_collect.hpp"

namespace lidarmesh {

void PointMapAssociation::setTarget(const RegistrationTarget& target) {
    if (cloud_ && target.points == cloud_ && target.version == version_) return;
    cloud_ = target.points;
    version_ = target.version;
    grid_.clear();
    if (!cloud_) return;
    grid_.reserve(cloud_->size() / 4 + 1);
    for (std::size_t i = 0; i < cloud_->size(); ++i) {
        grid_[voxelOf(cloud_->points[i], config_.max_distance)].push_back(static_cast<int>(i));
    }
}

void PointMapAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                    const Eigen::Vector3d&, Correspondences& out) const {
    out.clear();
    if (!cloud_ || cloud_->empty()) return;
    const double gate2 = config_.max_distance * config_.max_distance;
    const bool with_normals = cloud_->hasNormals();
    parallelCollect(points.size(), out, [&](std::size_t i, Correspondences& local) {
        const Voxel c = voxelOf(points[i], config_.max_distance);
        int best = -1;
        double best_d2 = std::numeric_limits<double>::max();
        for (int dx = -1; dx <= 1; ++dx) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = grid_.find(c + Voxel(dx, dy, dz));
                    if (it == grid_.end()) continue;
                    for (const int j : it->second) {
                        const double d2 = (cloud_->points[j] - points[i]).squaredNorm();
                        if (d2 < best_d2) {
                            best_d2 = d2;
                            best = j;
                        }
                    }
                }
            }
        }
        if (best < 0 || best_d2 > gate2) return;
        local.add(static_cast<int>(i), cloud_->points[best],
                  with_normals ? cloud_->normals[best] : Eigen::Vector3d::Zero());
    });
}

}  // namespace lidarmesh
