#pragma once
// A simulated world: the static scene as one triangle mesh, the objects that move through it,
// and the road the sensor vehicle follows.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/se3.hpp"
#include "core/triangle_mesh.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/road_path.hpp"

namespace lidarmesh::sim {

// A rigid object driving along a path at constant speed (a moving car): the dynamic objects
// that a static map must not keep, and that the ground-truth cloud leaves out.
struct MovingObject {
    TriangleMesh mesh;  // own frame: x forward, z up, origin on the ground
    std::shared_ptr<const RoadPath> path;
    double start = 0.0;  // arc length along the path at t = 0
    double speed = 0.0;  // m/s

    SE3 poseAt(double t) const;
};

struct World {
    std::string name;
    TriangleMesh static_mesh;
    // One flag per triangle of static_mesh: 1 on foliage (tree crowns, bushes), whose LiDAR
    // returns come from leaves at some depth inside the surface, or from nothing at all
    // (LidarConfig::foliage_depth, foliage_pass). The mesh is the crown's envelope.
    std::vector<std::uint8_t> foliage;
    // The static triangles of each small object by the curb (CityConfig::clutter).
    std::vector<TriangleRange> clutter;
    std::vector<MovingObject> moving;
    // The lane the sensor vehicle drives, and the arc length to start from (mid-straight);
    // null for a static sensor, which then sits at `static_sensor_pose`.
    std::shared_ptr<const RoadPath> route;
    double route_start = 0.0;
    SE3 static_sensor_pose;

    // All moving objects at time t, in world coordinates (empty if there are none).
    TriangleMesh movingMeshAt(double t) const;

    // Flags the static triangles `leaves` as foliage.
    void markFoliage(const TriangleRange& leaves);
    // Pads `foliage` with 0 to one flag per static triangle: a world builder's last step.
    void alignFoliage();
};

}  // namespace lidarmesh::sim
