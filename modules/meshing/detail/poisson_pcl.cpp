// pcl::Poisson (PoissonRecon as ported to PCL). It returns no densities: poisson_mesher.cpp
// counts the input points near each vertex instead. Its diagnostics on stdout are silenced
// (silenced_stdout.hpp); its warnings on stderr are left alone.
#include <algorithm>
#include <thread>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include "meshing/detail/poisson_backends.hpp"
#include "meshing/detail/silenced_stdout.hpp"

namespace lidarmesh::meshing_detail {

TriangleMesh poissonPcl(const PointCloud& points, const PoissonMesher::Config& config) {
    pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
    cloud->resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto& p = (*cloud)[i];
        p.x = static_cast<float>(points.points[i].x());
        p.y = static_cast<float>(points.points[i].y());
        p.z = static_cast<float>(points.points[i].z());
        p.normal_x = static_cast<float>(points.normals[i].x());
        p.normal_y = static_cast<float>(points.normals[i].y());
        p.normal_z = static_cast<float>(points.normals[i].z());
    }
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(config.depth);
    poisson.setScale(static_cast<float>(config.scale));
    poisson.setSolverDivide(config.solver_divide);
    poisson.setIsoDivide(config.iso_divide);
    poisson.setThreads(config.threads > 0
                           ? config.threads
                           : static_cast<int>(std::max(1U, std::thread::hardware_concurrency())));
    poisson.setInputCloud(cloud);
    pcl::PointCloud<pcl::PointNormal> vertices;
    std::vector<pcl::Vertices> polygons;
    {
        const SilencedStdout quiet;
        poisson.reconstruct(vertices, polygons);
    }

    TriangleMesh out;
    out.vertices.reserve(vertices.size());
    for (const auto& v : vertices) out.vertices.emplace_back(v.x, v.y, v.z);
    out.triangles.reserve(polygons.size());
    for (const auto& poly : polygons) {
        // Triangles, unless PCL hands out a polygon: then a fan.
        for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k) {
            out.triangles.emplace_back(static_cast<int>(poly.vertices[0]),
                                       static_cast<int>(poly.vertices[k]),
                                       static_cast<int>(poly.vertices[k + 1]));
        }
    }
    return out;
}

}  // namespace lidarmesh::meshing_detail
