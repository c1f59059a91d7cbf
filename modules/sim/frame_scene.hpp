#pragma once
// The world as a sensor sees it during one frame: the static BVH, built once, and the moving
// objects at the frame's time, in a small BVH rebuilt per frame. A ray's hit is the nearer of
// the two, flagged when it is on a moving object (those stay out of the ground truth). It also
// says which static triangles are foliage (World::foliage).

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "raycast/embree_scene.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

// One frame's rays (world frame) and their hits. Kept and reused from frame to frame: a scan's
// buffers are megabytes, and on these machines fresh memory costs more to fault in than the
// ray casting itself.
struct RayBatch {
    std::vector<Eigen::Vector3d> origins;     // one, or one per direction
    std::vector<Eigen::Vector3d> directions;  // unit
    std::vector<RayHit> hits;                 // triangle of the static or the moving mesh
    std::vector<std::uint8_t> moving;         // per hit: 1 if on a moving object
    std::vector<RayHit> moving_hits;          // scratch

    const Eigen::Vector3d& origin(std::size_t i) const {
        return origins.size() == 1 ? origins[0] : origins[i];
    }
};

class FrameScene {
public:
    // The moving objects are frozen at time t for the whole frame (they move ~1 m in a sweep).
    FrameScene(const EmbreeScene& static_scene, const World& world, double t);
    explicit FrameScene(const EmbreeScene& static_scene);

    // Casts batch.origins/directions, fills batch.hits and batch.moving.
    void intersect(RayBatch& batch, double t_near, double t_far) const;

    const EmbreeScene& staticScene() const { return static_; }
    // Whether a triangle of the static mesh is foliage (never, without a world).
    bool isFoliage(int static_triangle) const {
        return foliage_ && (*foliage_)[static_cast<std::size_t>(static_triangle)] != 0;
    }

private:
    const EmbreeScene& static_;
    std::unique_ptr<EmbreeScene> moving_;                 // null when nothing moves
    const std::vector<std::uint8_t>* foliage_ = nullptr;  // World::foliage, or null
};

}  // namespace lidarmesh::sim
