#include "sim/wall_world.hpp"

#include <cmath>

#include "sim/mesh_builder.hpp"
#include "sim/units.hpp"

namespace lidarmesh::sim {

void WallConfig::validate(const ConfigNode& node) const {
    require(distance > 0.05 && distance <= 100.0, node, "distance", "in (0.05, 100]", distance);
    require(width > 0.0, node, "width", "> 0", width);
    require(height > 0.0, node, "height", "> 0", height);
    require(std::abs(tilt) < 80.0, node, "tilt", "in (-80, 80)", tilt);
}

World buildWallWorld(const WallConfig& c, std::uint64_t /*seed: the wall is the same for all*/) {
    World world;
    world.name = "wall";
    // The wall's plane passes through (distance, 0, 0); its normal points back at the sensor.
    const double t = deg2rad(c.tilt);
    const Eigen::Vector3d centre(c.distance, 0.0, 0.0);
    const Eigen::Vector3d across(-std::sin(t), std::cos(t), 0.0);  // +y when not tilted
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d a = centre + 0.5 * c.width * across - 0.5 * c.height * up;
    const Eigen::Vector3d b = centre - 0.5 * c.width * across - 0.5 * c.height * up;
    MeshBuilder builder(world.static_mesh);
    // Seen from the sensor, +y is to the left: a (left) -> b (right) -> up is counter-clockwise.
    builder.addQuad(a, b, b + c.height * up, a + c.height * up);
    world.alignFoliage();
    world.static_sensor_pose = SE3::identity();
    return world;
}

}  // namespace lidarmesh::sim
