// map: {type: surfel}: on the PPM paper's wall (a ToF camera 1.3 m from a flat wall, 1 %
// range noise) the surfels converge to the plane and their number stays put while the sensor
// stands still; surfels contradicted by a wall that moved are removed; the exports (points
// with normals, discs, PLY) describe the same surfels.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "maps/surfel_map.hpp"
#include "normals/pca_normals.hpp"
#include "sim/simulator.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;

namespace {

std::unique_ptr<SurfelMap> buildSurfels(const std::string& yaml) {
    auto map = mapRegistry().create(ConfigNode::parse(yaml, "map.yaml"));
    auto* surfels = dynamic_cast<SurfelMap*>(map.get());
    REQUIRE(surfels != nullptr);
    map.release();
    return std::unique_ptr<SurfelMap>(surfels);
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// A 1 m x 1 m grid of points (5 cm apart) on the plane x = distance, normals towards the
// sensor at the origin.
Scan planeScan(double distance) {
    Scan s;
    for (int i = -10; i <= 10; ++i) {
        for (int j = -10; j <= 10; ++j) {
            s.points.emplace_back(distance, 0.05 * i, 0.05 * j);
            s.normals.emplace_back(-1.0, 0.0, 0.0);
        }
    }
    return s;
}

}  // namespace

TEST_CASE("surfel map: surfels of the wall converge to the plane, their count stays bounded",
          "[maps][surfel]") {
    // The wall world's ToF camera at half resolution (0.5 deg pixels), 100 frames.
    sim::SimulationConfig c;
    c.world = "wall";
    c.sensor = "tof";
    c.frames = 100;
    c.tof.width = 44;
    c.tof.height = 36;
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);
    PcaNormals::Config pca;
    pca.k = 60;
    pca.radius = 0.3;
    const PcaNormals normals(pca);
    auto map = buildSurfels("type: surfel\npixel_size: 1.0\n");
    std::vector<std::size_t> count;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        Scan scan = sim.frame(i).scan;
        normals.compute(scan);
        map->integrate(scan, sim.sensorPose(sim.frameTime(i)));
        count.push_back(map->size());
    }
    // The wall: x = 1.3 m, facing the sensor (-x).
    std::vector<double> angle, offset;
    for (const Surfel& s : map->surfels()) {
        angle.push_back(std::acos(std::min(1.0, -s.normal.x())) * 180.0 / 3.14159265358979);
        offset.push_back(std::abs(s.position.x() - 1.3));
    }
    REQUIRE(angle.size() > 1000);
    INFO("surfels " << angle.size() << " (after frame 10: " << count[9] << ", max "
                    << *std::max_element(count.begin(), count.end()) << "); normal error median "
                    << quantile(angle, 0.5) << " deg, 95 % " << quantile(angle, 0.95)
                    << " deg; plane offset median " << quantile(offset, 0.5) << " m, 95 % "
                    << quantile(offset, 0.95) << " m");
    CHECK(quantile(angle, 0.95) < 2.0);
    CHECK(quantile(offset, 0.95) < 0.01);
    // Bounded: after the first frames the count grows by no more than 5 %.
    CHECK(*std::max_element(count.begin() + 10, count.end()) <= 1.05 * double(count[9]));
    CHECK(map->memoryBytes() == map->size() * sizeof(Surfel));
}

TEST_CASE("surfel map: surfels contradicted by a moved wall are removed", "[maps][surfel]") {
    auto map = buildSurfels(
        "type: surfel\npixel_size: 1.0\ncell_size: 0.4\nmax_distance: 0.1\nunstable_age: 3\n");
    for (int i = 0; i < 3; ++i) map->integrate(planeScan(2.0), SE3::identity());
    const std::size_t before = map->size();
    REQUIRE(before == 21u * 21u);
    for (const Surfel& s : map->surfels()) CHECK(s.log_odds > 0.0F);
    // The wall moves 15 cm away: the old surfels stand between the sensor and every new point.
    for (int i = 0; i < 6; ++i) map->integrate(planeScan(2.15), SE3::identity());
    std::size_t old = 0;
    for (const Surfel& s : map->surfels()) old += s.position.x() < 2.1;
    CHECK(old == 0u);
    CHECK(map->size() == 21u * 21u);
}

TEST_CASE("surfel map: points with normals, discs and PLY export the same surfels",
          "[maps][surfel]") {
    auto map = buildSurfels("type: surfel\npixel_size: 1.0\nexport_discs: true\n");
    map->integrate(planeScan(2.0), SE3::identity());
    const PointCloud cloud = *map->cloud();
    REQUIRE(cloud.size() == map->size());
    REQUIRE(cloud.hasNormals());
    const RegistrationTarget target = map->target();
    REQUIRE(target.has(TargetKind::Points));
    CHECK(target.points->size() == map->size());
    const TriangleMesh discs = *map->mesh();
    CHECK(discs.triangles.size() == 8 * map->size());
    for (const auto& n : discs.triangle_normals) CHECK(n.x() == Approx(-1.0).margin(1e-9));
    const auto dir = test::scratchDir("surfel_ply");
    map->writePly((dir / "surfels.ply").string());
    CHECK(std::filesystem::file_size(dir / "surfels.ply") > map->size() * 40);
    // Without normals the map cannot make surfels, and says what to configure.
    Scan bare = planeScan(2.0);
    bare.normals.clear();
    REQUIRE_THROWS_AS(map->integrate(bare, SE3::identity()), DataError);
    REQUIRE_THROWS_WITH(map->integrate(bare, SE3::identity()), Catch::Contains("normals:"));
}
