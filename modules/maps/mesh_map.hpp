#pragma once
// map: {type: mesh} - PUMA's map (Vizzo et al. 2021, Sec. III-C): the last `window` registered
// scans in the world frame, meshed (mesher, then pruner) every `remesh_every` scans; the latest
// pruned local mesh is the registration target (ray casting). Every `fuser.every` scans the
// local mesh joins the global mesh, which is what mesh() returns.
//
//   map:
//     type: mesh
//     window: 30          # N
//     min_scans: 1        # scans before the first mesh (the reference: N, with bootstrap N)
//     remesh_every: 1     # k; 1 re-meshes after every scan, as the reference does
//     async: false        # true: re-mesh in a background thread, register on the latest mesh
//     max_target_age: 0   # > 0: no target from a mesh whose newest scan is older than this
//     voxel: 0.0          # > 0: one point per voxel before meshing (speed; the reference: 0)
//     mesher: {type: poisson, depth: 10}
//     pruner: {type: density_quantile, quantile: 0.1}
//     fuser:  {type: mesh_window, every: 30}   # M
//     global_mesh: {tile: 32, final_distance: 0, max_error: 0, spill: true}
//
// Until the first mesh exists target() is empty, and the pipeline registers frame to frame.
// With async: true, target() returns the latest finished mesh and never waits for meshing;
// fusion jobs are never skipped, so once finish() returns, mesh() equals the synchronous map's.
// global_mesh: the global mesh is kept as compact tiles (maps/detail/mesh_tiles.hpp): `tile`
// metres square, 12 bytes a vertex and a triangle. With final_distance > 0, a tile farther than
// that from every sensor position of the window just fused is final - no later window reaches
// it unless the drive comes back - and is decimated within max_error (> 0) and, with spill and
// an output folder (`lidarmesh run`), written to <out>/mesh_tiles/ and dropped from memory,
// so the map's memory follows the window rather than the drive. mesh.ply is written from the
// tiles one at a time. Spilling never changes the mesh; decimation changes it within
// max_error. A window meshes what its scans saw (puma.yaml: points within 50 m), so a
// final_distance beyond that range plus the mesher's reach keeps every tile a later window
// can touch on a drive that does not come back.
//
// max_target_age > 0 withholds a mesh whose window ended more than that many scans ago (the
// pipeline then registers against its bootstrap map): with async meshing on 2 cores the
// first mesh of the simulated city arrived 50 scans after its window ended, and registering
// on it cost up to 22 cm a frame.

#include <deque>
#include <memory>
#include <mutex>

#include "maps/detail/mesh_tiles.hpp"
#include "maps/detail/remesh_worker.hpp"
#include "maps/detail/window_cloud.hpp"
#include "maps/global_mesh_config.hpp"
#include "maps/map.hpp"
#include "maps/mesh_stage_slots.hpp"

namespace lidarmesh {

class MeshMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        int window = 30;
        int min_scans = 1;
        int remesh_every = 1;
        bool async = false;
        int max_target_age = 0;
        double voxel = 0.0;
        StageSpec<MesherSlot> mesher;
        StageSpec<PrunerSlot> pruner;
        StageSpec<FuserSlot> fuser;
        GlobalMeshConfig global_mesh;
        template <class V>
        void fields(V& v) {
            v("window", window, "scans in the local map (N)");
            v("min_scans", min_scans, "scans in the window before the first mesh");
            v("remesh_every", remesh_every, "re-mesh the local map every k scans");
            v("async", async, "re-mesh in a background thread (false: as the paper)");
            v("max_target_age", max_target_age,
              "register only on a mesh whose newest scan is at most this old [scans], 0 = any");
            v("voxel", voxel, "voxel-downsample the window before meshing [m], 0 = off");
            v("mesher", mesher, "meshes the window (lidarmesh stages mesher)");
            v("pruner", pruner, "prunes every local mesh (lidarmesh stages pruner)");
            v("fuser", fuser, "local meshes into the global mesh (lidarmesh stages fuser)");
            v("global_mesh", global_mesh, "how the global mesh is kept (tiles, decimation, spill)");
        }
        // Range checks, and: the pruner's required attributes must be provided by the mesher.
        void validate(const ConfigNode& node) const;
    };
    // Throws ConfigError if the pruner needs a vertex attribute the mesher does not provide.
    explicit MeshMap(const Config& config);
    ~MeshMap() override;

    std::vector<TargetKind> provides() const override { return {TargetKind::Mesh}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override;
    // Without async, when the next scan makes a re-mesh (or a fusion) due.
    bool replacesTargetOnIntegrate() const override;
    std::size_t memoryBytes() const override;
    // window_scans; local_mesh as PUMA counts a mesh (vertices x 3 x float64 + triangles x 3 x
    // int32, its Fig. 4) and local_mesh_attributes (normals, densities, view distances);
    // global_mesh, the tiles in memory (12 bytes a vertex and a triangle) and
    // global_mesh_attributes (float32 attributes, cut flags). Spilled tiles are not memory:
    // statistics() has them.
    std::vector<std::pair<std::string, std::size_t>> memoryParts() const override;
    // local_meshes (finished so far), local_vertices, local_triangles, global_vertices,
    // global_triangles, global_tiles, global_tiles_final, global_tiles_spilled,
    // global_mesh_bytes (the whole global mesh, compact: in memory and spilled), mesh_update_s
    // (mesh + prune of the latest local mesh; with async it
    // ran in the background, so the frame's own "map" time does not show it).
    std::vector<std::pair<std::string, double>> statistics() const override;
    void finish() override;
    // The global mesh (with a `fuser: {type: none}`, the latest local mesh).
    std::optional<TriangleMesh> mesh() const override;
    // mesh.ply from the tiles, one at a time.
    bool writeMesh(const std::string& path) const override;
    // Spilled tiles go to `folder` (global_mesh.spill).
    void setTileFolder(const std::string& folder) override;

    // The latest finished local mesh (null before the first one).
    std::shared_ptr<const TriangleMesh> localMesh() const;
    // Local meshes finished so far.
    std::uint64_t localMeshCount() const;

private:
    struct Due {
        bool remesh = false;
        bool fusion = false;
    };
    Due dueAfter(int more_scans) const;  // what is due once `more_scans` more are integrated
    void submit(bool then_fuse);
    void run(const maps_detail::RemeshJob& job);  // mesh, prune, publish, maybe fuse
    void fuse(const TriangleMesh& local, const maps_detail::WindowSnapshot& scans);
    void publishGlobalSizes();  // with global_mutex_ held

    Config config_;
    std::unique_ptr<Mesher> mesher_;
    std::unique_ptr<Pruner> pruner_;
    std::unique_ptr<Fuser> fuser_;

    // Owned by the caller's thread.
    std::deque<std::shared_ptr<const maps_detail::WindowScan>> window_;
    std::size_t window_bytes_ = 0;
    std::uint64_t integrated_ = 0;  // scans integrated so far
    int since_remesh_ = 0;
    int since_fusion_ = 0;

    // Written by whichever thread meshes. mutex_ guards the local mesh pointer and the sizes,
    // and is held only to swap them; global_mutex_ guards the global mesh while the fuser
    // changes it in place (taken before mutex_, never after).
    mutable std::mutex mutex_;
    std::shared_ptr<const TriangleMesh> local_;
    std::uint64_t local_newest_ = 0;  // integrated_ when local_'s window was taken
    std::uint64_t version_ = 0;
    mutable std::mutex global_mutex_;
    maps_detail::MeshTiles global_;
    struct Sizes {
        std::size_t vertices = 0, triangles = 0, geometry_bytes = 0, attribute_bytes = 0;
    };
    static Sizes sizesOf(const TriangleMesh& mesh);
    Sizes local_sizes_, global_sizes_;            // guarded by mutex_
    maps_detail::MeshTiles::Sizes global_tiles_;  // guarded by mutex_
    double mesh_update_s_ = 0.0;                  // guarded by mutex_

    std::unique_ptr<maps_detail::RemeshWorker> worker_;  // async only; last, stopped first
};

}  // namespace lidarmesh
