// Open3D's port of PoissonRecon (Kazhdan and Hoppe 2013). Its per-vertex density is the
// sample density of the octree at the vertex, which PUMA's reference code thresholds.
#include <thread>
#include <utility>

#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>

#include "meshing/detail/poisson_backends.hpp"

namespace lidarmesh::meshing_detail {

TriangleMesh poissonOpen3d(PointCloud&& points, const PoissonMesher::Config& config) {
    open3d::geometry::PointCloud cloud;
    cloud.points_ = std::move(points.points);
    cloud.normals_ = std::move(points.normals);
    points = PointCloud{};
    const int threads = config.threads > 0 ? config.threads : -1;
    auto [mesh, densities] = open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
        cloud, static_cast<std::size_t>(config.depth), 0.0F, static_cast<float>(config.scale),
        config.linear_fit, threads);
    TriangleMesh out;
    out.vertices = std::move(mesh->vertices_);
    out.triangles = std::move(mesh->triangles_);
    out.vertex_attributes["density"] = std::move(densities);
    return out;
}

}  // namespace lidarmesh::meshing_detail
