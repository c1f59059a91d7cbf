#pragma once
// map: {type: tsdf_blocks} - an incrementally meshed TSDF: each scan is fused into the OpenVDB
// TSDF of map: tsdf (VDBFusion, Vizzo et al. 2022), then only the blocks (8^3-sample leaves)
// whose samples it changed are re-meshed by marching cubes (as voxblox, Oleynikova et al.,
// IROS 2017, re-meshes its updated blocks), and each block is one geometry of an Embree scene
// that a commit rebuilds only where blocks changed. The scene is the ray-cast target of the
// next scan: the mesh is never more than the current scan behind, at the cost of the blocks a
// scan touches rather than of the whole map.
//
//   map:
//     type: tsdf_blocks
//     voxel_size: 0.1       # metres
//     truncation: 3.0       # voxels
//     weighting: constant   # constant | linear (drop-off behind the surface)
//     min_cosine: 1.0       # < 1: distances along the point normals, rays followed to
//                           # truncation / max(incidence cosine, this) (TsdfParams)
//     min_weight: 0.5       # a cell is meshed when its 8 samples all weigh at least this
//     max_range: 0.0        # integrate the points up to this range [m], 0 = all
//     target_range: 60.0    # blocks within this distance of the sensor are ray-cast [m], 0 = all
//     threads: 0            # re-meshing threads (TBB), 0 = all cores
//
// The global mesh, mesh(), is the union of all blocks, welded on the edges they share: no
// wall appears twice by construction. Blocks beyond target_range leave the scene but keep
// their mesh (re-meshed only if a later scan changes them). The target is a RayScene only
// (association ray_cast). Integration is serial (one result whatever the thread count);
// re-meshing runs in parallel, each block on its own, so its result does not depend on the
// thread count either.

#include <memory>
#include <unordered_map>

#include <tbb/task_arena.h>

#include "maps/detail/block_key.hpp"
#include "maps/map.hpp"

namespace lidarmesh {

class EmbreeBlockScene;

namespace maps_detail {
class TsdfVolume;
struct BlockMesh;
}  // namespace maps_detail

class BlockMeshMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        double voxel_size = 0.1;
        double truncation = 3.0;  // voxels
        std::string weighting = "constant";
        double min_cosine = 1.0;
        double min_weight = 0.5;
        double max_range = 0.0;
        double target_range = 60.0;
        int threads = 0;
        template <class V>
        void fields(V& v) {
            v("voxel_size", voxel_size, "voxel edge [m]");
            v("truncation", truncation, "truncation distance [voxels]");
            v("weighting", weighting, Choices{"constant", "linear"},
              "sample weight: constant, or linear drop-off behind the surface");
            v("min_cosine", min_cosine,
              "< 1: distances along the point normals, rays followed to truncation / "
              "max(incidence cosine, this); 1: projective distances");
            v("min_weight", min_weight, "cells with a lighter sample are not meshed");
            v("max_range", max_range, "integrate points up to this range [m], 0 = all");
            v("target_range", target_range,
              "ray-cast the blocks within this distance of the sensor [m], 0 = all");
            v("threads", threads, "re-meshing threads, 0 = all cores");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit BlockMeshMap(const Config& config);
    ~BlockMeshMap() override;

    std::vector<TargetKind> provides() const override { return {TargetKind::RayScene}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override;
    std::size_t memoryBytes() const override;
    // tsdf_grid, weight_grid, block_meshes.
    std::vector<std::pair<std::string, std::size_t>> memoryParts() const override;
    // integration_ms, extraction_ms, commit_ms (the last scan's update, split), blocks_remeshed,
    // blocks, scene_blocks, scene_triangles, mesh_latency_scans (scans integrated but not yet
    // in the target: 0, the update is synchronous).
    std::vector<std::pair<std::string, double>> statistics() const override;
    // The union of every block's mesh, welded.
    std::optional<TriangleMesh> mesh() const override;

    // The TSDF's marching cubes from scratch: every block re-meshed (what the blocks kept
    // incrementally must equal).
    TriangleMesh extractAll() const;

private:
    struct Block;
    void updateBlock(maps_detail::BlockKey key, maps_detail::BlockMesh&& mesh);
    bool inWindow(const Block& block) const;
    void setAttached(Block& block, bool attached);

    Config config_;
    std::unique_ptr<maps_detail::TsdfVolume> volume_;
    std::unique_ptr<tbb::task_arena> arena_;
    std::shared_ptr<EmbreeBlockScene> scene_;
    std::unordered_map<maps_detail::BlockKey, Block> blocks_;
    std::vector<unsigned> free_ids_;
    unsigned next_id_ = 0;
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
    std::uint64_t version_ = 0;
    double integration_ms_ = 0.0, extraction_ms_ = 0.0, commit_ms_ = 0.0;
    std::size_t remeshed_ = 0;
};

}  // namespace lidarmesh
