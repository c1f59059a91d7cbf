#pragma once
// The world as a sensor sees it during one frame: the static BVH, built once, and the moving
// objects at the frame's time, in a small BVH rebuilt per frame. A ray's hit is the nearer of
// the two, and says which it came from (moving objects stay out of the ground truth).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "raycast/embree_scene.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

struct SceneHit {
    RayHit ray;           // triangle indexes the static mesh, or the moving mesh if `moving`
    bool moving = false;
    bool hit() const { return ray.hit(); }
};

class FrameScene {
public:
    // The moving objects are frozen at time t for the whole frame (they move ~1 m in a sweep).
    FrameScene(const EmbreeScene& static_scene, const World& world, double t);
    explicit FrameScene(const EmbreeScene& static_scene);

    void intersect(const std::vector<Eigen::Vector3d>& origins,
                   const std::vector<Eigen::Vector3d>& directions, double t_near, double t_far,
                   std::vector<SceneHit>& hits) const;

    const EmbreeScene& staticScene() const { return static_; }

private:
    const EmbreeScene& static_;
    std::unique_ptr<EmbreeScene> moving_;  // null when nothing moves
};

}  // namespace lidarmesh::sim
