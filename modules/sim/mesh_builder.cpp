#include "sim/mesh_builder.hpp"

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "sim/units.hpp"

namespace lidarmesh::sim {

namespace {

Eigen::Vector3d rotateZ(const Eigen::Vector3d& v, double heading) {
    const double c = std::cos(heading), s = std::sin(heading);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

}  // namespace

int MeshBuilder::addVertex(const Eigen::Vector3d& v) {
    mesh_.vertices.push_back(v);
    return static_cast<int>(mesh_.vertices.size()) - 1;
}

void MeshBuilder::addTriangle(int a, int b, int c) { mesh_.triangles.emplace_back(a, b, c); }

void MeshBuilder::addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    const int i = addVertex(a), j = addVertex(b), k = addVertex(c), l = addVertex(d);
    addTriangle(i, j, k);
    addTriangle(i, k, l);
}

void MeshBuilder::addHexahedron(const Eigen::Vector3d (&p)[8], bool bottom) {
    // Sides: bottom edge k -> k+1 runs counter-clockwise seen from above, so (k, k+1, k+5, k+4)
    // faces outwards.
    for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4;
        addQuad(p[k], p[n], p[n + 4], p[k + 4]);
    }
    addQuad(p[4], p[5], p[6], p[7]);
    if (bottom) addQuad(p[0], p[3], p[2], p[1]);
}

void MeshBuilder::addBox(const Eigen::Vector3d& base_centre, const Eigen::Vector3d& size,
                         double heading, bool bottom) {
    const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
    const std::array<Eigen::Vector2d, 4> footprint = {
        Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy), Eigen::Vector2d(hx, hy),
        Eigen::Vector2d(-hx, hy)};
    Eigen::Vector3d corners[8];
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d local(footprint[k].x(), footprint[k].y(), 0.0);
        corners[k] = base_centre + rotateZ(local, heading);
        corners[k + 4] = corners[k] + Eigen::Vector3d(0.0, 0.0, size.z());
    }
    addHexahedron(corners, bottom);
}

void MeshBuilder::addCylinder(const Eigen::Vector3d& base_centre, double radius, double height,
                              int segments) {
    const int first = static_cast<int>(mesh_.vertices.size());
    for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * kPi * k / segments;
        const Eigen::Vector3d r(radius * std::cos(a), radius * std::sin(a), 0.0);
        addVertex(base_centre + r);
        addVertex(base_centre + r + Eigen::Vector3d(0.0, 0.0, height));
    }
    const int top = addVertex(base_centre + Eigen::Vector3d(0.0, 0.0, height));
    for (int k = 0; k < segments; ++k) {
        const int b0 = first + 2 * k, t0 = b0 + 1;
        const int b1 = first + 2 * ((k + 1) % segments), t1 = b1 + 1;
        addTriangle(b0, b1, t1);
        addTriangle(b0, t1, t0);
        addTriangle(top, t0, t1);
    }
}

void MeshBuilder::addCylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                                   double radius, double length, int segments) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
    const int first = static_cast<int>(mesh_.vertices.size());
    for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * kPi * k / segments;
        const Eigen::Vector3d r(radius * std::cos(a), radius * std::sin(a), 0.0);
        addVertex(centre + q * (r - Eigen::Vector3d(0.0, 0.0, 0.5 * length)));
        addVertex(centre + q * (r + Eigen::Vector3d(0.0, 0.0, 0.5 * length)));
    }
    const int low = addVertex(centre - 0.5 * length * axis);
    const int high = addVertex(centre + 0.5 * length * axis);
    for (int k = 0; k < segments; ++k) {
        const int b0 = first + 2 * k, t0 = b0 + 1;
        const int b1 = first + 2 * ((k + 1) % segments), t1 = b1 + 1;
        addTriangle(b0, b1, t1);
        addTriangle(b0, t1, t0);
        addTriangle(high, t0, t1);
        addTriangle(low, b1, b0);
    }
}

void MeshBuilder::addEllipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                               int subdivisions) {
    // The icosahedron: the cyclic permutations of (0, +-1, +-phi).
    const double phi = 0.5 * (1.0 + std::sqrt(5.0));
    std::vector<Eigen::Vector3d> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                      {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                      {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& p : v) p.normalize();
    std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            v.push_back((v[a] + v[b]).normalized());
            return midpoint[key] = static_cast<int>(v.size()) - 1;
        };
        std::vector<Eigen::Vector3i> next;
        next.reserve(4 * f.size());
        for (const auto& t : f) {
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            next.emplace_back(t[0], ab, ca);
            next.emplace_back(t[1], bc, ab);
            next.emplace_back(t[2], ca, bc);
            next.emplace_back(ab, bc, ca);
        }
        f = std::move(next);
    }
    const int first = static_cast<int>(mesh_.vertices.size());
    for (const auto& p : v) addVertex(centre + p.cwiseProduct(radii));
    for (const auto& t : f) addTriangle(first + t[0], first + t[1], first + t[2]);
}

void MeshBuilder::addGableRoof(const Eigen::Vector3d& base_centre, double hx, double hy,
                               double height, double heading) {
    auto at = [&](double x, double y, double z) {
        return Eigen::Vector3d(base_centre + rotateZ(Eigen::Vector3d(x, y, z), heading));
    };
    // Two slopes, then the two gable ends.
    addQuad(at(hx, hy, 0), at(-hx, hy, 0), at(-hx, 0, height), at(hx, 0, height));
    addQuad(at(-hx, -hy, 0), at(hx, -hy, 0), at(hx, 0, height), at(-hx, 0, height));
    const int a = addVertex(at(hx, -hy, 0)), b = addVertex(at(hx, hy, 0)),
              c = addVertex(at(hx, 0, height));
    addTriangle(a, b, c);
    const int d = addVertex(at(-hx, hy, 0)), e = addVertex(at(-hx, -hy, 0)),
              g = addVertex(at(-hx, 0, height));
    addTriangle(d, e, g);
}

void MeshBuilder::addMesh(const TriangleMesh& local, const Eigen::Isometry3d& pose) {
    const int offset = static_cast<int>(mesh_.vertices.size());
    for (const auto& v : local.vertices) mesh_.vertices.push_back(pose * v);
    for (const auto& t : local.triangles) {
        mesh_.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
    }
}

}  // namespace lidarmesh::sim
