#include "maps/detail/surfel_export.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/error.hpp"

namespace lidarmesh::maps_detail {

TriangleMesh surfelDiscs(const std::vector<Surfel>& surfels, int segments) {
    constexpr double kTwoPi = 6.28318530717958647692;
    TriangleMesh mesh;
    mesh.vertices.reserve(surfels.size() * static_cast<std::size_t>(segments + 1));
    mesh.triangles.reserve(surfels.size() * static_cast<std::size_t>(segments));
    for (const Surfel& s : surfels) {
        // An orthonormal basis (u, v, normal) of the disc.
        const Eigen::Vector3d& n = s.normal;
        const Eigen::Vector3d a =
            std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d u = n.cross(a).normalized();
        const Eigen::Vector3d v = n.cross(u);
        const int centre = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(s.position);
        for (int k = 0; k < segments; ++k) {
            const double t = kTwoPi * k / segments;
            mesh.vertices.push_back(s.position +
                                    double(s.radius) * (std::cos(t) * u + std::sin(t) * v));
        }
        for (int k = 0; k < segments; ++k) {
            mesh.triangles.emplace_back(centre, centre + 1 + k, centre + 1 + (k + 1) % segments);
        }
    }
    mesh.computeTriangleNormals();
    return mesh;
}

void writeSurfelPly(const std::string& path, const std::vector<Surfel>& surfels) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw DataError(path + ": cannot open for writing");
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << surfels.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
           "property float nx\nproperty float ny\nproperty float nz\n"
           "property float radius\nproperty float log_odds\n"
           "property int created\nproperty int updated\nend_header\n";
    for (const Surfel& s : surfels) {
        const float f[8] = {static_cast<float>(s.position.x()),
                            static_cast<float>(s.position.y()),
                            static_cast<float>(s.position.z()),
                            static_cast<float>(s.normal.x()),
                            static_cast<float>(s.normal.y()),
                            static_cast<float>(s.normal.z()),
                            s.radius,
                            s.log_odds};
        const std::int32_t t[2] = {s.created, s.updated};
        out.write(reinterpret_cast<const char*>(f), sizeof(f));
        out.write(reinterpret_cast<const char*>(t), sizeof(t));
    }
    if (!out) throw DataError(path + ": writing the surfels failed");
}

}  // namespace lidarmesh::maps_detail
