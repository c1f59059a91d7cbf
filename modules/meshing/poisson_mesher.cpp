#include "meshing/poisson_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "meshing/detail/point_support.hpp"
#include "meshing/detail/poisson_backends.hpp"

namespace lidarmesh {

namespace meshing_detail {

double finestCell(const PointCloud& points, const PoissonMesher::Config& config) {
    if (points.empty()) return 0.0;
    Eigen::Vector3d lo = points.points.front(), hi = lo;
    for (const auto& p : points.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).maxCoeff() * config.scale / std::ldexp(1.0, config.depth);
}

}  // namespace meshing_detail

namespace {

// The points with a usable normal (unit length), shifted by `centre` so the solvers' floats
// keep millimetres at kilometre coordinates.
PointCloud usablePoints(const PointCloud& in, Eigen::Vector3d& centre) {
    PointCloud out;
    if (!in.hasNormals()) return out;
    out.points.reserve(in.size());
    out.normals.reserve(in.size());
    centre.setZero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const double len = in.normals[i].norm();
        if (!(len > 1e-9) || !in.points[i].allFinite()) continue;
        out.points.push_back(in.points[i]);
        out.normals.push_back(in.normals[i] / len);
        centre += in.points[i];
        ++n;
    }
    if (n == 0) return out;
    centre /= static_cast<double>(n);
    for (auto& p : out.points) p -= centre;
    return out;
}

// Zero-area triangles have no normal to register against.
void dropDegenerateTriangles(TriangleMesh& mesh) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (mesh.triangle_normals[i].squaredNorm() == 0.0) continue;
        mesh.triangles[j] = mesh.triangles[i];
        mesh.triangle_normals[j] = mesh.triangle_normals[i];
        ++j;
    }
    mesh.triangles.resize(j);
    mesh.triangle_normals.resize(j);
}

}  // namespace

TriangleMesh PoissonMesher::reconstruct(const PointCloud& input) const {
    Eigen::Vector3d centre;
    PointCloud usable = usablePoints(input, centre);
    return reconstructUsable(std::move(usable), centre);
}

TriangleMesh PoissonMesher::reconstruct(PointCloud&& input) const {
    Eigen::Vector3d centre;
    PointCloud usable = usablePoints(input, centre);
    input = PointCloud{};
    return reconstructUsable(std::move(usable), centre);
}

TriangleMesh PoissonMesher::reconstructUsable(PointCloud&& usable,
                                              const Eigen::Vector3d& centre) const {
    if (usable.size() < 10) return {};
    const double cell = meshing_detail::finestCell(usable, config_);
    // The solver consumes its copy before it solves (poisson_backends.hpp); the density count
    // and the trim need the positions after it (24 B a point under the solver's peak).
    const bool counts = config_.density == "support" || config_.max_distance > 0.0;
    const std::vector<Eigen::Vector3d> positions =
        counts ? usable.points : std::vector<Eigen::Vector3d>{};
    TriangleMesh mesh = config_.backend == "pcl"
                            ? meshing_detail::poissonPcl(std::move(usable), config_)
                            : meshing_detail::poissonOpen3d(std::move(usable), config_);
    // One kd-tree over the usable points serves the support density and the trimming.
    std::unique_ptr<meshing_detail::PointSupport> support;
    auto near_input = [&]() -> const meshing_detail::PointSupport& {
        if (!support) support = std::make_unique<meshing_detail::PointSupport>(positions);
        return *support;
    };
    if (config_.density == "support") {
        const double radius = config_.density_radius > 0.0 ? config_.density_radius : 2.0 * cell;
        mesh.vertex_attributes["density"] = near_input().supportDensity(mesh.vertices, radius);
    }
    if (config_.max_distance > 0.0 && !mesh.vertices.empty()) {
        mesh.keepVertices(near_input().anyWithin(mesh.vertices, config_.max_distance));
    }
    for (auto& v : mesh.vertices) v += centre;
    mesh.computeTriangleNormals();
    dropDegenerateTriangles(mesh);
    mesh.removeUnreferencedVertices();
    return mesh;
}

}  // namespace lidarmesh
