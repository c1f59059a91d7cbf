// The built-in data associations: one line each.
#include "association/mesh_sample_association.hpp"
#include "association/nearest_neighbor_association.hpp"
#include "association/point_map_association.hpp"
#include "association/ray_cast_association.hpp"
#include "association/voxel_hash_association.hpp"

namespace lidarmesh {

Registry<Association>& associationRegistry() {
    static Registry<Association> registry = [] {
        Registry<Association> r("association");
        r.add<RayCastAssociation>("ray_cast", "first hit of the ray through each point (PUMA)");
        r.add<NearestNeighborAssociation>("nearest_neighbor", "nearest mesh vertex");
        r.add<MeshSampleAssociation>("mesh_sample", "nearest point sampled on the triangles");
        r.add<PointMapAssociation>("point_map", "nearest point of a point map (kd-tree)");
        r.add<VoxelHashAssociation>("voxel_hash", "nearest point in the 27 voxels of a voxel map");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
