// The built-in maps: one line each.
#include "maps/block_mesh_map.hpp"
#include "maps/last_scan_map.hpp"
#include "maps/mesh_map.hpp"
#include "maps/ppm_map.hpp"
#include "maps/surfel_map.hpp"
#include "maps/tsdf_map.hpp"
#include "maps/voxel_point_map.hpp"

namespace lidarmesh {

Registry<Map>& mapRegistry() {
    static Registry<Map> registry = [] {
        Registry<Map> r("map");
        r.add<LastScanMap>("last_scan", "the previous scan only (frame-to-frame ICP)");
        r.add<VoxelPointMap>("points", "voxel-hashed raw points (frame-to-map ICP, Fig. 4 baseline)");
        r.add<MeshMap>("mesh", "sliding-window Poisson mesh and global mesh (PUMA)");
        r.add<PpmMap>("ppm", "probabilistic polygonal mesh, refined online (Cahier et al. 2011)");
        r.add<TsdfMap>("tsdf", "OpenVDB TSDF, marching-cubes mesh (VDBFusion)");
        r.add<BlockMeshMap>("tsdf_blocks",
                            "OpenVDB TSDF re-meshed block by block, ray-cast in place");
        r.add<SurfelMap>("surfel", "surfels with stability log-odds (SuMa)");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
