// The pcl backend of mesher: {type: poisson} drives PCL's bundled PoissonRecon itself
// (modules/meshing/detail/poisson_pcl.cpp): its mesh must be pcl::Poisson's, bit for bit, and
// repeated solves must not hold on to memory (pcl::Poisson loses a derivative table a solve
// and keeps the last octree until the next one).

#include <malloc.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define LIDARMESH_TEST_SANITIZED_HEAP 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LIDARMESH_TEST_SANITIZED_HEAP 1
#endif

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>
#include <catch2/catch.hpp>

#include "meshing/detail/poisson_backends.hpp"
#include "meshing/detail/silenced_stdout.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

// Two scans of the simulated city, centred as poisson_mesher.cpp centres them (unit normals).
const PointCloud& centredCity() {
    static const PointCloud cloud = [] {
        const test::SimScans s = test::cityScans(2, 2, 0, 20.0);
        PointCloud c = test::worldCloud(s);
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto& p : c.points) centre += p;
        centre /= static_cast<double>(c.size());
        for (auto& p : c.points) p -= centre;
        for (auto& n : c.normals) n.normalize();
        return c;
    }();
    return cloud;
}

PoissonMesher::Config pclConfig(int depth, int divide) {
    PoissonMesher::Config c;
    c.backend = "pcl";
    c.density = "support";
    c.depth = depth;
    c.threads = 1;
    c.solver_divide = divide;
    c.iso_divide = divide;
    return c;
}

// What pcl::Poisson makes of the same points, as vertices and triangles.
TriangleMesh pclPoisson(const PointCloud& points, const PoissonMesher::Config& config) {
    pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
    for (std::size_t i = 0; i < points.size(); ++i) {
        pcl::PointNormal p;
        p.getVector3fMap() = points.points[i].cast<float>();
        p.getNormalVector3fMap() = points.normals[i].cast<float>();
        cloud->push_back(p);
    }
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(config.depth);
    poisson.setScale(static_cast<float>(config.scale));
    poisson.setSolverDivide(config.solver_divide);
    poisson.setIsoDivide(config.iso_divide);
    poisson.setThreads(config.threads);
    poisson.setInputCloud(cloud);
    pcl::PointCloud<pcl::PointNormal> vertices;
    std::vector<pcl::Vertices> polygons;
    {
        const meshing_detail::SilencedStdout quiet;
        poisson.reconstruct(vertices, polygons);
    }
    TriangleMesh out;
    for (const auto& v : vertices) out.vertices.emplace_back(v.x, v.y, v.z);
    for (const auto& poly : polygons) {
        if (poly.vertices.size() != 3) FAIL("pcl::Poisson returned a polygon, not a triangle");
        out.triangles.emplace_back(static_cast<int>(poly.vertices[0]),
                                   static_cast<int>(poly.vertices[1]),
                                   static_cast<int>(poly.vertices[2]));
    }
    return out;
}

// Bytes the process has allocated through malloc (glibc: the main arena and mmapped chunks).
std::size_t heapInUse() {
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
}

}  // namespace

TEST_CASE("poisson pcl: the mesh is pcl::Poisson's, bit for bit", "[meshing][poisson][pcl]") {
    // Divide 8 (PCL's default) and 6 (block solver and extraction from depth 6), and a divide
    // below PoissonRecon's minimum depth (5), which both raise to 5.
    const int divide = GENERATE(8, 6, 3);
    INFO("solver and iso divide " << divide);
    const PointCloud& points = centredCity();
    const auto config = pclConfig(8, divide);
    const TriangleMesh expected = pclPoisson(points, config);
    const TriangleMesh mesh = meshing_detail::poissonPcl(PointCloud(points), config);
    REQUIRE(expected.triangles.size() > 10000);
    REQUIRE(mesh.vertices.size() == expected.vertices.size());
    REQUIRE(mesh.triangles.size() == expected.triangles.size());
    CHECK(mesh.vertices == expected.vertices);
    CHECK(mesh.triangles == expected.triangles);
}

TEST_CASE("poisson pcl: repeated solves return their memory", "[meshing][poisson][pcl]") {
#ifdef LIDARMESH_TEST_SANITIZED_HEAP
    WARN("skipped: the sanitizer owns malloc, mallinfo2() does not see its heap");
    return;
#endif
    // Depth 9: pcl::Poisson would lose 1023^2 floats (4.2 MB) a solve and keep the octree.
    const PointCloud& points = centredCity();
    const auto config = pclConfig(9, 8);
    const std::size_t triangles =
        meshing_detail::poissonPcl(PointCloud(points), config).triangles.size();
    REQUIRE(triangles > 10000);
    for (int solve = 0; solve < 2; ++solve) {
        const std::size_t before = heapInUse();
        REQUIRE(meshing_detail::poissonPcl(PointCloud(points), config).triangles.size() ==
                triangles);
        const std::size_t after = heapInUse();
        INFO("solve " << solve << ": " << before << " bytes in use before, " << after << " after");
        CHECK(after <= before + 64 * 1024);
    }
}
