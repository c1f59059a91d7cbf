#include "sim/frame_scene.hpp"

namespace lidarmesh::sim {

FrameScene::FrameScene(const EmbreeScene& static_scene) : static_(static_scene) {}

FrameScene::FrameScene(const EmbreeScene& static_scene, const World& world, double t)
    : static_(static_scene) {
    if (!world.moving.empty()) moving_ = std::make_unique<EmbreeScene>(world.movingMeshAt(t));
}

void FrameScene::intersect(const std::vector<Eigen::Vector3d>& origins,
                           const std::vector<Eigen::Vector3d>& directions, double t_near,
                           double t_far, std::vector<SceneHit>& hits) const {
    std::vector<RayHit> fixed;
    static_.intersect(origins, directions, t_near, t_far, fixed);
    hits.resize(fixed.size());
    for (std::size_t i = 0; i < fixed.size(); ++i) hits[i] = {fixed[i], false};
    if (!moving_) return;
    std::vector<RayHit> moving;
    moving_->intersect(origins, directions, t_near, t_far, moving);
    for (std::size_t i = 0; i < moving.size(); ++i) {
        if (moving[i].hit() && (!hits[i].hit() || moving[i].t < hits[i].ray.t)) {
            hits[i] = {moving[i], true};
        }
    }
}

}  // namespace lidarmesh::sim
