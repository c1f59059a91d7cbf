#pragma once
// A ray-cast scene of many small meshes (blocks), each its own Embree geometry, updated in
// place: after setBlock() / removeBlock(), commit() rebuilds only the BVHs of the changed
// blocks and the top level over all of them (Embree's two-level build of a scene flagged
// RTC_SCENE_FLAG_DYNAMIC), not the whole scene. map: {type: tsdf_blocks} keeps one block per
// TSDF leaf here, so the scan just integrated is the target of the next one at the cost of
// the blocks it touched.
//
// As in EmbreeScene, Embree works in float on coordinates shifted by a fixed offset (give the
// first sensor position), and each hit's distance is recomputed in double from the plane of
// the hit triangle. RayHit::triangle is the index in the hit block's mesh.
//
// Not thread-safe: setBlock / removeBlock / commit must not overlap intersect().

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "raycast/ray_caster.hpp"

namespace lidarmesh {

class EmbreeBlockScene : public RayCaster {
public:
    explicit EmbreeBlockScene(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
    ~EmbreeBlockScene() override;
    EmbreeBlockScene(const EmbreeBlockScene&) = delete;
    EmbreeBlockScene& operator=(const EmbreeBlockScene&) = delete;

    // Block `id` (any unsigned, best dense from 0) becomes `mesh` (world frame), replacing
    // what it held; an empty mesh removes it. Seen by rays after the next commit(). With the
    // mesh's vertex normals, its hits report the normal interpolated there (HitSurface).
    void setBlock(unsigned id, const TriangleMesh& mesh);
    // setBlock of each (id, mesh), ids distinct: the buffers and hit surfaces are filled in
    // parallel (TBB), the scene itself is changed on the calling thread.
    void setBlocks(const std::vector<std::pair<unsigned, const TriangleMesh*>>& blocks);
    void removeBlock(unsigned id);
    bool contains(unsigned id) const;
    // Rebuilds what changed since the last commit (none: nothing happens).
    void commit();

    void intersect(const std::vector<Eigen::Vector3d>& origins,
                   const std::vector<Eigen::Vector3d>& directions, double t_near, double t_far,
                   std::vector<RayHit>& hits) const override;
    // Of the blocks in the scene.
    std::size_t numTriangles() const override;
    std::size_t numBlocks() const;
    // Blocks set or removed since the last commit.
    std::size_t pendingBlocks() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lidarmesh
