#pragma once
// The small objects of the worlds, low-poly but with the silhouettes a LiDAR sees: cars,
// trees, bushes, street lamps, signs, fences, houses. Positions are the point on the ground
// under the object; headings are radians about z (0 = along +x).

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/random.hpp"

namespace lidarmesh::sim {

// A car in its own frame (x forward, z up, origin on the ground under its centre), about
// 100 triangles: body, cabin, four wheels. Length, width and height vary with `rng`.
TriangleMesh makeCar(Rng& rng);

// Trunk and a jittered ellipsoid crown, `height` overall, the crown at most `max_radius` wide.
// Trees and bushes return the triangles of their leaves (World::markFoliage).
TriangleRange addTree(MeshBuilder& b, const Eigen::Vector3d& ground, double height,
                      double max_radius, Rng& rng);
TriangleRange addBush(MeshBuilder& b, const Eigen::Vector3d& ground, double radius, Rng& rng);
// A pole with an arm reaching `reach` metres towards `heading` and a lamp head on it.
void addStreetLamp(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double height,
                   double reach);
// A pole with a plate facing `heading`.
void addSign(MeshBuilder& b, const Eigen::Vector3d& ground, double heading);
// A utility pole with a cross arm.
void addUtilityPole(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double height);
// Posts every ~2 m and two rails, from `from` to `to` (ground points), `height` tall.
void addFence(MeshBuilder& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
              double height);
// A house: walls on a footprint `length` x `width` centred at `ground`, and a gable roof.
void addHouse(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double length,
              double width, double wall_height, double roof_height);

}  // namespace lidarmesh::sim
