#include "sim/props.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh::sim {

namespace {
Eigen::Vector3d headingVector(double heading) {
    return {std::cos(heading), std::sin(heading), 0.0};
}
}  // namespace

TriangleMesh makeCar(Rng& rng) {
    TriangleMesh car;
    MeshBuilder b(car);
    const double length = rng.uniform(3.9, 4.9);
    const double width = rng.uniform(1.7, 1.9);
    const double clearance = 0.28, body_top = rng.uniform(0.9, 1.0);
    const double roof = rng.uniform(1.38, 1.55);
    b.addBox({0.0, 0.0, clearance}, {length, width, body_top - clearance}, 0.0, true);
    // The cabin: a hexahedron narrowing to the roof, set back from the bonnet.
    const double x0 = -0.38 * length, x1 = 0.18 * length;  // cabin base
    const double r0 = -0.30 * length, r1 = 0.02 * length;  // roof
    const double wb = 0.5 * width - 0.05, wr = 0.5 * width - 0.18;
    const Eigen::Vector3d cabin[8] = {{x0, -wb, body_top}, {x1, -wb, body_top}, {x1, wb, body_top},
                                      {x0, wb, body_top},  {r0, -wr, roof},     {r1, -wr, roof},
                                      {r1, wr, roof},      {r0, wr, roof}};
    b.addHexahedron(cabin);
    const double wheel_r = 0.32, axle = 0.33 * length;
    for (const double x : {-axle, axle}) {
        for (const double side : {-1.0, 1.0}) {
            b.addCylinderAlong({x, side * (0.5 * width - 0.1), wheel_r}, Eigen::Vector3d::UnitY(),
                               wheel_r, 0.22, 6);
        }
    }
    return car;
}

TriangleRange addTree(MeshBuilder& b, const Eigen::Vector3d& ground, double height,
                      double max_radius, Rng& rng) {
    const double trunk_height = height * rng.uniform(0.35, 0.5);
    const double trunk_radius = 0.08 + 0.03 * height;
    // The trunk starts below the ground so that it meets sloped terrain without a gap.
    b.addCylinder(ground - Eigen::Vector3d(0, 0, 0.3), trunk_radius, trunk_height + 0.5, 6);
    const double crown_v = 0.5 * (height - trunk_height);
    const double crown_h = std::min(crown_v * rng.uniform(0.7, 1.3), max_radius / 1.15);
    const int first = static_cast<int>(b.mesh().vertices.size());
    const Eigen::Vector3d centre = ground + Eigen::Vector3d(0, 0, trunk_height + crown_v);
    const std::size_t first_leaf = b.numTriangles();
    b.addEllipsoid(centre, {crown_h, crown_h, crown_v}, 1);
    const TriangleRange crown = {first_leaf, b.numTriangles()};
    // Jitter the crown radially so that no two trees look alike.
    for (std::size_t i = first; i < b.mesh().vertices.size(); ++i) {
        Eigen::Vector3d& v = b.mesh().vertices[i];
        v = centre + (v - centre) * rng.uniform(0.85, 1.15);
    }
    return crown;
}

TriangleRange addBush(MeshBuilder& b, const Eigen::Vector3d& ground, double radius, Rng& rng) {
    const double squash = rng.uniform(0.5, 0.8);
    const std::size_t first = b.numTriangles();
    b.addEllipsoid(ground + Eigen::Vector3d(0, 0, 0.4 * radius * squash),
                   {radius, radius * rng.uniform(0.7, 1.0), radius * squash}, 1);
    return {first, b.numTriangles()};
}

void addStreetLamp(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double height,
                   double reach) {
    b.addCylinder(ground, 0.09, height, 8);
    const Eigen::Vector3d dir = headingVector(heading);
    const Eigen::Vector3d arm_base = ground + Eigen::Vector3d(0, 0, height - 0.3);
    b.addBox(arm_base + 0.5 * reach * dir, {reach, 0.08, 0.08}, heading, true);
    b.addBox(arm_base + reach * dir - Eigen::Vector3d(0, 0, 0.15), {0.6, 0.3, 0.15}, heading, true);
}

void addSign(MeshBuilder& b, const Eigen::Vector3d& ground, double heading) {
    b.addCylinder(ground, 0.04, 2.6, 6);
    // The plate: 0.7 m square, 3 cm thick, its face towards `heading`.
    b.addBox(ground + Eigen::Vector3d(0, 0, 2.0) + 0.06 * headingVector(heading), {0.03, 0.7, 0.7},
             heading, true);
}

void addUtilityPole(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double height) {
    b.addCylinder(ground - Eigen::Vector3d(0, 0, 0.3), 0.14, height + 0.3, 6);
    b.addBox(ground + Eigen::Vector3d(0, 0, height - 0.6), {0.12, 2.2, 0.12}, heading, true);
}

void addFence(MeshBuilder& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
              double height) {
    const Eigen::Vector3d span = to - from;
    const double length = span.head<2>().norm();
    if (length < 0.5) return;
    const double heading = std::atan2(span.y(), span.x());
    const int posts = std::max(2, static_cast<int>(std::ceil(length / 2.0)) + 1);
    for (int k = 0; k < posts; ++k) {
        const Eigen::Vector3d p = from + span * (static_cast<double>(k) / (posts - 1));
        b.addBox(p - Eigen::Vector3d(0, 0, 0.2), {0.08, 0.08, height + 0.2}, heading);
    }
    const Eigen::Vector3d mid = 0.5 * (from + to);
    for (const double z : {0.3 * height, 0.85 * height}) {
        b.addBox(mid + Eigen::Vector3d(0, 0, z), {length, 0.04, 0.1}, heading, true);
    }
}

void addHouse(MeshBuilder& b, const Eigen::Vector3d& ground, double heading, double length,
              double width, double wall_height, double roof_height) {
    b.addBox(ground, {length, width, wall_height}, heading);
    // Eaves overhang the walls by 0.3 m.
    b.addGableRoof(ground + Eigen::Vector3d(0, 0, wall_height), 0.5 * length + 0.3,
                   0.5 * width + 0.3, roof_height, heading);
}

}  // namespace lidarmesh::sim
