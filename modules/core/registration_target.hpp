#pragma once
// What a map offers to register a scan against: triangles (for ray casting and mesh sampling)
// and/or points with normals (for nearest-neighbour search). An association stage states which
// kinds it accepts; a map states which it provides. That one rule lets "PUMA's odometry on a
// TSDF mesh" or "the PPM mesh as the odometry's map" be a configuration change.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

class RayCaster;  // modules/raycast/ray_caster.hpp

enum class TargetKind { Mesh, Points, RayScene };

std::string toString(TargetKind kind);

struct RegistrationTarget {
    std::shared_ptr<const TriangleMesh> mesh;  // world frame, with triangle normals
    std::shared_ptr<const PointCloud> points;  // world frame
    // Changes whenever the content changes, so an association rebuilds its index only then.
    std::uint64_t version = 0;
    // RayScene: a scene the map has committed already (map: tsdf_blocks), ray-cast as it is
    // instead of a BVH built from `mesh`; set only when it holds triangles, and valid until
    // the map's next integrate().
    std::shared_ptr<const RayCaster> ray_scene = nullptr;

    bool has(TargetKind kind) const {
        if (kind == TargetKind::RayScene) return ray_scene != nullptr;
        return kind == TargetKind::Mesh ? (mesh && !mesh->empty()) : (points && !points->empty());
    }
};

}  // namespace lidarmesh
