#pragma once
// First-hit ray casting against a triangle mesh with Embree 3 (Wald et al., "Embree: a kernel
// framework for efficient CPU ray tracing", SIGGRAPH 2014).
//
// Embree works in float. Two things keep the answers exact at km scale: the scene is shifted
// by the centre of the mesh's bounding box before it is handed to Embree, so float vertices
// carry millimetre-or-better precision; and the distance of every hit is recomputed in double
// precision from the plane of the hit triangle, so Embree only decides *which* triangle is hit.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "raycast/ray_caster.hpp"

namespace lidarmesh {

// RayHit::triangle is the index into the mesh's triangles.
class EmbreeScene : public RayCaster {
public:
    // Builds the BVH. An empty mesh gives a scene that never hits.
    explicit EmbreeScene(const TriangleMesh& mesh);
    ~EmbreeScene() override;
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;
    EmbreeScene(EmbreeScene&&) noexcept;
    EmbreeScene& operator=(EmbreeScene&&) noexcept;

    // Casts the rays origins[i or 0] + t * directions[i], t in [t_near, t_far]. `origins` has
    // one element (a shared origin) or one per direction. Directions need not be unit length.
    // hits is resized to directions.size(). Runs on all cores (TBB), Embree ray streams inside.
    void intersect(const std::vector<Eigen::Vector3d>& origins,
                   const std::vector<Eigen::Vector3d>& directions, double t_near, double t_far,
                   std::vector<RayHit>& hits) const override;

    std::size_t numTriangles() const override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lidarmesh
