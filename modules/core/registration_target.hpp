#pragma once
// What a map offers to register a scan against: triangles (for ray casting and mesh sampling)
// and/or points with normals (for nearest-neighbour search), either as a flat cloud (searched
// with a kd-tree the association builds) or kept by the map in a voxel hash that it updates in
// place (searched as it is, no index to rebuild). An association stage states which
// kinds it accepts; a map states which it provides. That one rule lets "PUMA's odometry on a
// TSDF mesh" or "the PPM mesh as the odometry's map" be a configuration change.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/triangle_mesh.hpp"
#include "core/voxel_hash_map.hpp"

namespace lidarmesh {

class RayCaster;  // modules/raycast/ray_caster.hpp

enum class TargetKind { Mesh, Points, Voxels, RayScene };

std::string toString(TargetKind kind);

struct RegistrationTarget {
    std::shared_ptr<const TriangleMesh> mesh;  // world frame, with triangle normals
    std::shared_ptr<const PointCloud> points;  // world frame
    // Changes whenever the content changes, so an association rebuilds its index only then.
    std::uint64_t version = 0;
    // World frame. The map updates it in place after registration, so an association may use
    // it only until the next integrate().
    std::shared_ptr<const VoxelHashMap> voxels;
    // RayScene: a scene the map has committed already (map: tsdf_blocks), ray-cast as it is
    // instead of a BVH built from `mesh`; set only when it holds triangles, and valid until
    // the map's next integrate().
    std::shared_ptr<const RayCaster> ray_scene;

    // One kind each (a brace list would have to name every field).
    static RegistrationTarget ofMesh(std::shared_ptr<const TriangleMesh> mesh,
                                     std::uint64_t version) {
        RegistrationTarget t;
        t.mesh = std::move(mesh);
        t.version = version;
        return t;
    }
    static RegistrationTarget ofPoints(std::shared_ptr<const PointCloud> points,
                                       std::uint64_t version) {
        RegistrationTarget t;
        t.points = std::move(points);
        t.version = version;
        return t;
    }
    static RegistrationTarget ofVoxels(std::shared_ptr<const VoxelHashMap> voxels,
                                       std::uint64_t version) {
        RegistrationTarget t;
        t.voxels = std::move(voxels);
        t.version = version;
        return t;
    }

    bool has(TargetKind kind) const {
        switch (kind) {
            case TargetKind::Mesh:
                return mesh && !mesh->empty();
            case TargetKind::Points:
                return points && !points->empty();
            case TargetKind::Voxels:
                return voxels && !voxels->empty();
            case TargetKind::RayScene:
                return ray_scene != nullptr;
        }
        return false;
    }
};

}  // namespace lidarmesh
