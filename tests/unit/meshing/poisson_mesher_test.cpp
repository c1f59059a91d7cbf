// mesher: {type: poisson} on a simulated city with ground-truth poses: the pruned mesh lies on
// the world's surface and covers what the scans saw, with either backend; density pruning
// drops the vertices that lie far from the input; points handed over (the map's window) give
// the mesh that points lent give.

#include <catch2/catch.hpp>

#include "meshing/detail/point_support.hpp"
#include "meshing/poisson_mesher.hpp"
#include "pruning/density_pruners.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

const test::SimScans& cityWindow() {
    // Three scans 0.2 s apart (about 5 m of driving), returns up to 20 m.
    static const test::SimScans scans = test::cityScans(3, 2, 0, 20.0);
    return scans;
}

// backend "open3d" (octree density), "pcl" or "open3d_support" (input points nearby).
PoissonMesher::Config poissonConfig(const std::string& variant, int depth, double max_distance) {
    PoissonMesher::Config c;
    c.backend = variant == "pcl" ? "pcl" : "open3d";
    c.density = variant == "open3d" ? "octree" : "support";
    c.depth = depth;
    c.threads = 1;
    c.max_distance = max_distance;
    return c;
}

}  // namespace

TEST_CASE("poisson: the mesh of a simulated city lies within 5 cm of the world",
          "[meshing][poisson]") {
    // Depth 8 on a 45 m cube: 19 cm cells. PUMA's 10 % density pruning, and the surface
    // farther than 30 cm from every scan point trimmed (mesher max_distance).
    const auto backend = GENERATE(as<std::string>{}, "open3d", "pcl", "open3d_support");
    INFO("backend " << backend);
    const test::SimScans& s = cityWindow();
    const PointCloud cloud = test::worldCloud(s);

    TriangleMesh mesh = PoissonMesher(poissonConfig(backend, 8, 0.3)).reconstruct(cloud);
    REQUIRE(mesh.hasAttribute("density"));
    REQUIRE(mesh.triangle_normals.size() == mesh.triangles.size());
    mesh.validate("poisson mesh");
    DensityQuantilePruner(DensityQuantilePruner::Config{}).prune(mesh);
    REQUIRE(mesh.triangles.size() > 20000);

    // Accuracy: 95 % of the mesh's surface within 5 cm of the world mesh.
    const auto samples = test::sampleSurface(mesh, 0.1);
    const auto to_world = test::distancesToMesh(samples, s.world, 0.25);
    const double within_5cm = test::fractionBelow(to_world, 0.05);
    // Coverage: the mesh passes within 10 cm of 95 % of the scanned points.
    std::vector<Eigen::Vector3d> every_20th;
    for (std::size_t i = 0; i < cloud.size(); i += 20) every_20th.push_back(cloud.points[i]);
    const double covered = test::fractionBelow(test::distancesToMesh(every_20th, mesh, 0.25), 0.1);
    WARN(backend << ": " << mesh.vertices.size() << " vertices, " << 100 * within_5cm
                 << " % of the surface within 5 cm of the world, median "
                 << 100 * test::quantile(to_world, 0.5) << " cm; " << 100 * covered
                 << " % of the scan points within 10 cm of the mesh");
    CHECK(within_5cm >= 0.95);
    CHECK(covered >= 0.95);
}

TEST_CASE("poisson: density pruning removes the vertices far from the input points",
          "[meshing][poisson]") {
    const test::SimScans& s = cityWindow();
    const PointCloud cloud = test::worldCloud(s);
    // pcl: density = input points within two cells (minus the distance to the nearest one
    // for a vertex with none).
    const TriangleMesh full = PoissonMesher(poissonConfig("pcl", 8, 0.0)).reconstruct(cloud);

    // Distance of every vertex to the input (via the support count at growing radii).
    const meshing_detail::PointSupport support(cloud.points);
    const auto near_1m = support.anyWithin(full.vertices, 1.0);
    const auto far = static_cast<std::size_t>(std::count(near_1m.begin(), near_1m.end(), false));
    // Poisson closes the surface: without pruning, much of it is far from any scan point.
    REQUIRE(far > full.vertices.size() / 20);

    TriangleMesh pruned = full;
    DensityQuantilePruner(DensityQuantilePruner::Config{}).prune(pruned);
    const auto kept_near = support.anyWithin(pruned.vertices, 1.0);
    const auto kept_far =
        static_cast<std::size_t>(std::count(kept_near.begin(), kept_near.end(), false));
    // The lowest 10 % of densities go, and they are the far vertices first: none survives
    // (they are about 5 % of the vertices, and the unsupported ones rank below every supported
    // one).
    CHECK(pruned.vertices.size() <= 0.91 * static_cast<double>(full.vertices.size()));
    CHECK(kept_far == 0);
    WARN("vertices farther than 1 m from the input: " << far << " of " << full.vertices.size()
                                                      << " before pruning, " << kept_far << " of "
                                                      << pruned.vertices.size() << " after");

    // max_distance trims them outright: none survives.
    const TriangleMesh trimmed = PoissonMesher(poissonConfig("pcl", 8, 1.0)).reconstruct(cloud);
    const auto trimmed_near = support.anyWithin(trimmed.vertices, 1.0);
    CHECK(std::count(trimmed_near.begin(), trimmed_near.end(), false) == 0);
    CHECK(trimmed.vertices.size() > pruned.vertices.size() / 2);
}

TEST_CASE("poisson: points without normals are ignored, nothing gives nothing",
          "[meshing][poisson]") {
    PointCloud cloud;
    cloud.points = {{0, 0, 0}, {1, 0, 0}};
    cloud.normals = {{0, 0, 0}, {0, 0, 0}};
    CHECK(PoissonMesher(PoissonMesher::Config{}).reconstruct(cloud).empty());
    CHECK(PoissonMesher(PoissonMesher::Config{}).reconstruct(PointCloud{}).empty());
}

TEST_CASE("poisson: points handed over give the mesh that points lent give", "[meshing][poisson]") {
    // The map hands its window over (Mesher::reconstruct(PointCloud&&)), so the mesher frees it
    // before it solves; the density count and the trim must still see the same points.
    const auto backend = GENERATE(as<std::string>{}, "pcl", "open3d_support");
    INFO("backend " << backend);
    const PointCloud cloud = test::worldCloud(cityWindow());
    const PoissonMesher poisson(poissonConfig(backend, 7, 0.3));
    const TriangleMesh lent = poisson.reconstruct(cloud);
    PointCloud copy = cloud;
    const Mesher& mesher = poisson;  // as the map calls it
    const TriangleMesh handed = mesher.reconstruct(std::move(copy));
    CHECK(copy.empty());  // taken
    REQUIRE(lent.triangles.size() > 5000);
    CHECK(handed.vertices == lent.vertices);
    CHECK(handed.triangles == lent.triangles);
    CHECK(handed.vertex_attributes == lent.vertex_attributes);
}
