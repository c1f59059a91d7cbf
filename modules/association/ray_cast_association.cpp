#include "association/ray_cast_association.hpp"

namespace lidarmesh {

void RayCastAssociation::setTarget(const RegistrationTarget& target) {
    if (target.ray_scene) {
        mesh_ = nullptr;
        scene_ = target.ray_scene;
        return;
    }
    if (mesh_ && target.mesh == mesh_ && target.version == version_) return;
    mesh_ = target.mesh;
    version_ = target.version;
    scene_ = mesh_ ? std::make_shared<const EmbreeScene>(*mesh_) : nullptr;
}

void RayCastAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                   const Eigen::Vector3d& origin, Correspondences& out) const {
    out.clear();
    if (!scene_ || scene_->numTriangles() == 0) return;
    // Directions are the unnormalised point offsets, so t = 1 is the point itself.
    std::vector<Eigen::Vector3d> directions(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) directions[i] = points[i] - origin;
    std::vector<RayHit> hits;
    scene_->intersect({origin}, directions, 0.0, config_.range_margin, hits);
    const double gate2 = config_.max_distance * config_.max_distance;
    out.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!hits[i].hit()) continue;
        const Eigen::Vector3d q = origin + hits[i].t * directions[i];
        if ((q - points[i]).squaredNorm() > gate2) continue;
        out.add(static_cast<int>(i), q, hits[i].normal);
    }
}

}  // namespace lidarmesh
