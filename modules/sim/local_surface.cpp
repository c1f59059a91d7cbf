#include "sim/local_surface.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh::sim {

namespace {

struct Splitter {
    const Eigen::Vector3d& centre;
    double radius;
    double max_edge2;
    TriangleMesh& out;

    // Could any part of the triangle lie within the sphere? (Its bounding sphere about the
    // centroid does not reach it otherwise.)
    bool nearCentre(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c) const {
        const Eigen::Vector3d m = (a + b + c) / 3.0;
        const double reach = std::sqrt(std::max({(a - m).squaredNorm(), (b - m).squaredNorm(),
                                                 (c - m).squaredNorm()}));
        return (m - centre).norm() - reach <= radius;
    }

    void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
        if (!nearCentre(a, b, c)) return;
        const double longest = std::max({(a - b).squaredNorm(), (b - c).squaredNorm(),
                                         (c - a).squaredNorm()});
        if (longest > max_edge2) {
            const Eigen::Vector3d ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
            add(a, ab, ca);
            add(ab, b, bc);
            add(ca, bc, c);
            add(ab, bc, ca);
            return;
        }
        if (((a + b + c) / 3.0 - centre).norm() > radius) return;
        const int i = static_cast<int>(out.vertices.size());
        out.vertices.insert(out.vertices.end(), {a, b, c});
        out.triangles.emplace_back(i, i + 1, i + 2);
    }
};

}  // namespace

TriangleMesh localSurface(const TriangleMesh& world, const Eigen::Vector3d& centre, double radius,
                          double max_edge) {
    TriangleMesh out;
    Splitter split{centre, radius, max_edge * max_edge, out};
    for (const auto& t : world.triangles) {
        split.add(world.vertices[t[0]], world.vertices[t[1]], world.vertices[t[2]]);
    }
    out.computeTriangleNormals();
    out.computeVertexNormals();
    return out;
}

}  // namespace lidarmesh::sim
