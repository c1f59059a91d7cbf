#include "sim/frame_scene.hpp"

namespace lidarmesh::sim {

FrameScene::FrameScene(const EmbreeScene& static_scene) : static_(static_scene) {}

FrameScene::FrameScene(const EmbreeScene& static_scene, const World& world, double t)
    : static_(static_scene) {
    if (!world.moving.empty()) moving_ = std::make_unique<EmbreeScene>(world.movingMeshAt(t));
    if (!world.foliage.empty()) foliage_ = &world.foliage;
}

void FrameScene::intersect(RayBatch& batch, double t_near, double t_far) const {
    static_.intersect(batch.origins, batch.directions, t_near, t_far, batch.hits);
    batch.moving.assign(batch.hits.size(), 0);
    if (!moving_) return;
    moving_->intersect(batch.origins, batch.directions, t_near, t_far, batch.moving_hits);
    for (std::size_t i = 0; i < batch.hits.size(); ++i) {
        const RayHit& m = batch.moving_hits[i];
        if (m.hit() && (!batch.hits[i].hit() || m.t < batch.hits[i].t)) {
            batch.hits[i] = m;
            batch.moving[i] = 1;
        }
    }
}

}  // namespace lidarmesh::sim
