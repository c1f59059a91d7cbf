#pragma once
// map: {type: tsdf_blocks} - an incrementally meshed TSDF: each scan is fused into the OpenVDB
// TSDF of map: tsdf (VDBFusion, Vizzo et al. 2022), then only the blocks (8^3-sample leaves)
// whose samples it changed are re-meshed by marching cubes (as voxblox, Oleynikova et al.,
// IROS 2017, re-meshes its updated blocks), and the scene chunks holding them are rebuilt in
// an Embree scene whose commit rebuilds only those. The scene is the ray-cast target of the
// next scan: the mesh is never more than the current scan behind, at the cost of the blocks
// a scan changes rather than of the whole map.
//
//   map:
//     type: tsdf_blocks
//     voxel_size: 0.1          # metres
//     truncation: 3.0          # voxels
//     weighting: constant      # constant | linear (drop-off behind the surface)
//     min_cosine: 1.0          # < 1: distances along the point normals (TsdfParams)
//     min_weight: 0.5          # a cell is meshed when its 8 samples all weigh at least this
//     fill_holes: 0            # interpolate unobserved gaps up to this many samples wide
//                              # before meshing (maps_detail::meshBlock), 0 = off
//     integration_voxel: 0.0   # integrate one point (the mean) a voxel of this size [m], 0 = all
//     max_range: 0.0           # integrate the points up to this range [m], 0 = all
//     remesh_tolerance: 0.0    # re-mesh a block once its samples moved this much [m]
//     scene_chunk: 4           # blocks along a scene geometry's edge (4: 3.2 m at 0.1 m)
//     target_range: 60.0       # chunks within this distance of the sensor are ray-cast [m]
//     threads: 0               # integration and re-meshing threads (TBB), 0 = all cores
//     async: false             # true: update the map in a background thread (latency 1 scan)
//     hit_normals: interpolated  # interpolated (vertex normals at the hit) | facet
//     mesh_max_error: 0.0      # decimate mesh() within this distance [m], 0 = off
//     evict_distance: 0.0      # blocks farther than this leave the TSDF for the global mesh
//     global_mesh: {tile: 32, final_distance: 0, max_error: 0, spill: true}
//
// Why the 8^3 blocks are grouped into chunks for Embree: a scan changes thousands of blocks,
// and one Embree geometry per block costs more in per-geometry build overhead and in
// top-level traversal than the triangles themselves.
//
// remesh_tolerance > 0 trades exactness of the target for time: a block's changes near the
// surface (TsdfVolume::integrate) are summed, a bound on how far its surface moved since it
// was meshed, and it is re-meshed once they reach the tolerance; a block without a surface is
// re-meshed as soon as a first-seen sample brings a sign its samples lacked (only then can
// surface appear in it). finish() re-meshes what is left, so the final mesh() is exact; with
// 0 every updated block is re-meshed after every scan. A LiDAR scan updates nearly every
// block in view, and with 2 cm noise and few rays a sample the largest change of a block's
// samples is often centimetres, so the bound withholds little: measured on the city at
// ground-truth poses, 4.8k blocks a scan at 1 cm, 3.6k at 3 cm, 2.2k at 10 cm, of 4.7k with
// surface.

// Blocks whose chunk lies beyond target_range are not re-meshed until it comes within range
// (or finish()): no ray is cast on them before, and with max_range beyond target_range they
// are a third of the blocks a scan changes.

// hit_normals: a marching-cubes facet of 10 cm voxels tilts by up to ~10 degrees from its
// neighbours on a noisy wall, so with facet normals a point's point-to-plane residual jumps
// as its ray crosses from facet to facet, and ICP dithers instead of converging (15 of 15
// iterations a scan on the city). The vertex normals (area-weighted within each block),
// interpolated at the hit, vary continuously: measured on 40 city frames, 10 iterations a
// scan and 4.8 mm instead of 6.0 mm a frame.

// With async: true, integrate() hands the scan to a background thread and returns: scan k
// is integrated and re-meshed while scan k+1 registers, into the second of two Embree scenes
// (double buffered: no ray is cast on a scene being rebuilt), which becomes the target once
// integrate(k+1) has waited for it. The target of scan k+1 thus holds scans 0..k-1, a latency
// of one scan, whatever the timing (each update waits for the one before): runs repeat
// exactly. The cost: each scene applies the chunk changes of two updates.

// evict_distance > 0 bounds the map by what is near the sensor rather than by the drive:
// every 10 scans, the blocks whose chunk lies farther than that from the sensor (beyond
// max_range and target_range, so no ray reaches them or is cast on them) are re-meshed if
// pending, their meshes join the global mesh tiles (maps/detail/mesh_tiles.hpp, welded to
// what is already there), and their TSDF samples are dropped. Tiles farther than
// global_mesh.final_distance are then final: decimated within global_mesh.max_error and, with
// spill and an output folder, written to <out>/mesh_tiles/. The tile work (welding,
// decimation, writing) runs in a background thread, one batch after another, so the scan
// that triggers it does not wait for it. A drive that comes back within
// evict_distance of an evicted block starts that block afresh: its surface is meshed again
// beside the evicted one.
//
// The global mesh, mesh(), is the union of all blocks, welded on the edges they share: no
// wall appears twice by construction. Chunks beyond target_range leave the scene but their
// blocks keep their meshes. The target is a RayScene only (association ray_cast).
// Integration and re-meshing run in parallel, and their result does not depend on the thread
// count (TsdfVolume::integrate applies each sample's updates in ray order; each block is
// meshed on its own).

#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_map>

#include <tbb/task_arena.h>

#include "maps/detail/block_key.hpp"
#include "maps/detail/mesh_tiles.hpp"
#include "maps/global_mesh_config.hpp"
#include "maps/map.hpp"

namespace lidarmesh {

class EmbreeBlockScene;

namespace maps_detail {
class TsdfVolume;
class IntegrationPoints;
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
        int fill_holes = 0;
        double integration_voxel = 0.0;
        double max_range = 0.0;
        double remesh_tolerance = 0.0;
        int scene_chunk = 4;
        double target_range = 60.0;
        int threads = 0;
        bool async = false;
        std::string hit_normals = "interpolated";
        double mesh_max_error = 0.0;
        double evict_distance = 0.0;
        GlobalMeshConfig global_mesh;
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
            v("fill_holes", fill_holes,
              "interpolate gaps of unobserved samples up to this wide along an axis, 0 = off");
            v("integration_voxel", integration_voxel,
              "integrate the mean point of each voxel of this size [m], 0 = every point");
            v("max_range", max_range, "integrate points up to this range [m], 0 = all");
            v("remesh_tolerance", remesh_tolerance,
              "re-mesh a block once its distances moved this much [m], 0 = at every change");
            v("scene_chunk", scene_chunk, "blocks along the edge of one ray-cast geometry");
            v("target_range", target_range,
              "ray-cast the chunks within this distance of the sensor [m], 0 = all");
            v("threads", threads, "integration and re-meshing threads, 0 = all cores");
            v("async", async,
              "update in a background thread: the next scan registers on the mesh of the "
              "scans before the last (latency 1 scan)");
            v("hit_normals", hit_normals, Choices{"interpolated", "facet"},
              "normal of a ray's hit: the block's vertex normals interpolated there, or the "
              "hit triangle's");
            v("mesh_max_error", mesh_max_error,
              "decimate the global mesh (mesh(), mesh.ply) within this distance of its "
              "surface [m], 0 = off");
            v("evict_distance", evict_distance,
              "blocks farther than this from the sensor leave the TSDF and join the global "
              "mesh tiles [m], 0 = keep every block");
            v("global_mesh", global_mesh,
              "the tiles evicted blocks are kept in (with evict_distance > 0)");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit BlockMeshMap(const Config& config);
    ~BlockMeshMap() override;

    std::vector<TargetKind> provides() const override { return {TargetKind::RayScene}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override;
    std::size_t memoryBytes() const override;
    // tsdf_grid (distances and weights), block_meshes, global_mesh and global_mesh_attributes
    // (evicted blocks' tiles in memory).
    std::vector<std::pair<std::string, std::size_t>> memoryParts() const override;
    // integration_ms, extraction_ms, commit_ms (the update behind the target, split),
    // blocks_remeshed, blocks_pending (changed, under the tolerance or beyond target_range),
    // blocks, scene_chunks, scene_triangles, mesh_latency_scans (scans integrated but not yet
    // in the target: 0, or 1 with async while an update runs), evicted_blocks, global_tiles,
    // global_tiles_spilled, global_mesh_bytes (evicted tiles, compact, in memory and spilled).
    std::vector<std::pair<std::string, double>> statistics() const override;
    // Waits for the update in flight, re-meshes the blocks still pending and makes the target
    // hold every scan.
    void finish() override;
    // The union of every block's mesh, welded (after the update in flight), and decimated
    // within mesh_max_error if set (fusion/mesh_decimation.hpp).
    std::optional<TriangleMesh> mesh() const override;
    // With evict_distance > 0, mesh.ply streamed from the tiles (finish() evicts every block).
    bool writeMesh(const std::string& path) const override;
    void setTileFolder(const std::string& folder) override;

    // loop_closure.rebuild_mesh: a keyframe keeps the rays this map casts (its points within
    // max_range, one a voxel of integration_voxel, in the sensor frame), and rebuildSurface()
    // fuses them at the corrected poses into this fresh map without any scene or per-scan
    // re-meshing: each block is meshed once, when it leaves the TSDF or at finish(). Knowing
    // every pose, a block leaves only once no later keyframe comes within evict_distance of
    // it, so a place the drive returns to is one volume, fused from both visits.
    bool rebuildsSurface() const override { return true; }
    Scan keyframeScan(const Scan& scan) const override;
    void rebuildSurface(const std::vector<SE3>& poses,
                        const std::function<Scan(std::size_t)>& scan_of) override;

    // The TSDF's marching cubes from scratch: every block re-meshed (what the blocks kept
    // incrementally must equal).
    TriangleMesh extractAll() const;

private:
    struct SceneSlot;
    // What an update measured, shown by statistics() and memoryParts() once its scene is the
    // target.
    struct UpdateReport {
        double integration_ms = 0.0, extraction_ms = 0.0, commit_ms = 0.0;
        std::size_t remeshed = 0, pending = 0, blocks = 0, chunks = 0, triangles = 0;
        std::size_t evicted = 0;
        maps_detail::MeshTiles::Sizes tiles;
        std::vector<std::pair<std::string, std::size_t>> memory;
    };
    // Integrates the scan, re-meshes the blocks due and brings scene slot `slot` up to date.
    void integrateNow(const Scan& scan, const SE3& pose, SceneSlot& slot);
    // Re-meshes the blocks and marks their chunks stale in both slots.
    void remesh(const std::vector<maps_detail::BlockKey>& keys);
    // Block `key`'s new mesh (empty: it has no surface now), its chunk marked stale.
    void replaceBlock(maps_detail::BlockKey key, maps_detail::BlockMesh mesh);
    // Sets the slot's scene to the window's chunks as the blocks now are, and commits it.
    void syncScene(SceneSlot& slot);
    TriangleMesh chunkMesh(maps_detail::BlockKey chunk_key) const;
    void report(const SceneSlot& slot);
    // Moves the blocks farther than `distance` from origin_ out of the TSDF into the tiles;
    // then finalises the tiles beyond final_distance.
    void evictFarBlocks(double distance);
    // Moves `keys` out of the TSDF into the tiles, re-meshing first the pending blocks that
    // read their samples; then the tiles farther than final_distance from every one of
    // `positions` become final.
    void evictLeaving(const std::vector<maps_detail::BlockKey>& keys,
                      std::vector<Eigen::Vector3d> positions, double final_distance);
    // finish(), with nothing pending and the scenes released: with evict_distance > 0, every
    // block, every tile final.
    void evictAll();
    // Empties the scenes (each stays, without chunks) and hands the freed heap back.
    void releaseScenes();
    // Moves `keys` out of the TSDF and the blocks into the tiles (in the background); then the
    // tiles farther than final_distance from every one of `positions` (all, if it is empty)
    // become final.
    void evictBlocks(const std::vector<maps_detail::BlockKey>& keys,
                     std::vector<Eigen::Vector3d> positions, double final_distance);
    // evictBlocks' work on tile_work_, one batch after the other.
    void addToTiles(TriangleMesh evicted, const std::vector<Eigen::Vector3d>& positions,
                    double final_distance);
    // Waits for the tile work in flight; rethrows its error.
    void waitForTiles() const;
    // Waits for the update in flight (async), making its scene the target; rethrows its error.
    void join();
    maps_detail::BlockKey chunkOf(maps_detail::BlockKey block) const;
    Eigen::Vector3d chunkCentre(maps_detail::BlockKey chunk_key) const;  // world frame
    bool inWindow(const Eigen::Vector3d& chunk_centre) const;
    // In pending_: a block that is due but outside the window.
    static constexpr float kDue = std::numeric_limits<float>::infinity();
    // Samples read around a block beyond its cells: as many as the widest gap filled.
    int margin() const { return config_.fill_holes; }

    Config config_;
    int chunk_shift_ = 2;  // log2(scene_chunk)
    std::unique_ptr<maps_detail::TsdfVolume> volume_;
    std::unique_ptr<maps_detail::IntegrationPoints> rays_;  // the scan's, kept for their buffers
    std::unique_ptr<tbb::task_arena> arena_;
    std::unordered_map<maps_detail::BlockKey, maps_detail::BlockMesh> blocks_;  // non-empty
    // Summed change since meshed, or kDue.
    std::unordered_map<maps_detail::BlockKey, float> pending_;
    // Blocks meshed empty: the signs their observed samples had (bit 0 -, bit 1 +).
    std::unordered_map<maps_detail::BlockKey, std::uint8_t> empty_signs_;
    // Chunks with a surface: how many of their blocks have one.
    std::unordered_map<maps_detail::BlockKey, int> chunk_blocks_;
    // One scene, or two with async: slots_[front_] is the target.
    std::vector<std::unique_ptr<SceneSlot>> slots_;
    std::size_t front_ = 0;
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
    std::uint64_t version_ = 0;
    // The update in flight (async) and what it will report.
    std::future<void> running_;
    UpdateReport next_report_;
    UpdateReport report_;           // of the target
    maps_detail::MeshTiles tiles_;  // evicted blocks' meshes, changed by tile_work_ only
    mutable std::future<void> tile_work_;
    mutable std::mutex tiles_mutex_;
    maps_detail::MeshTiles::Sizes tile_sizes_;  // guarded by tiles_mutex_
    std::size_t evicted_ = 0;
    std::uint64_t integrated_ = 0;
    bool rebuilding_ = false;  // rebuildSurface(): no scene is kept
};

}  // namespace lidarmesh
