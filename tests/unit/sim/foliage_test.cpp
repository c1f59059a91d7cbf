// Foliage: the worlds flag their tree crowns and bushes, and the LiDAR returns from a leaf
// inside them (lidar.foliage_depth) or, through a gap, not at all (lidar.foliage_pass), while
// the ground truth stays on the crowns' surface.

#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/city_world.hpp"
#include "sim/rural_world.hpp"
#include "sim/simulator.hpp"
#include "sim/wall_world.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

constexpr std::size_t kCrownTriangles = 80;  // an icosphere subdivided once

std::size_t countFoliage(const World& w) {
    return static_cast<std::size_t>(std::count(w.foliage.begin(), w.foliage.end(), 1));
}

// A frame of the rural road, by woods and hedgerows (the city's crowns are mostly above the
// HDL-64's +2 deg), without range noise or dropouts, so that every hit of the frame's rays
// gives the scan's next point (the rays are firing-major, and so are the points).
SimulationConfig exactRural() {
    SimulationConfig c = sim_test::quickConfig("rural", "hdl64", 1);
    c.lidar.range_noise = 0.0;
    c.lidar.dropout = 0.0;
    return c;
}

bool isReturn(const RayHit& h, const SimulationConfig& c) {
    return h.hit() && h.t >= c.lidar.min_range;
}

}  // namespace

TEST_CASE("the worlds flag the triangles of tree crowns and bushes as foliage", "[sim][foliage]") {
    const World city = buildCityWorld(CityConfig{}, 1);
    REQUIRE(city.foliage.size() == city.static_mesh.triangles.size());
    const std::size_t leaves = countFoliage(city);
    CHECK(leaves > 100 * kCrownTriangles);  // a few hundred street trees
    CHECK(leaves % kCrownTriangles == 0);   // whole crowns, no trunk
    for (std::size_t i = 0; i < city.foliage.size(); ++i) {
        if (!city.foliage[i]) continue;
        // Above a trunk of 35 to 50 % of the 5 to 9 m tree: 1.7 m or more over the sidewalk.
        for (int k = 0; k < 3; ++k) {
            REQUIRE(city.static_mesh.vertices[city.static_mesh.triangles[i][k]].z() > 1.5);
        }
    }

    const World rural = buildRuralWorld(RuralConfig{}, 1);
    REQUIRE(rural.foliage.size() == rural.static_mesh.triangles.size());
    CHECK(countFoliage(rural) > 500 * kCrownTriangles);  // woods and hedgerows
    CHECK(countFoliage(rural) % kCrownTriangles == 0);

    const World wall = buildWallWorld(WallConfig{}, 1);
    CHECK(wall.foliage == std::vector<std::uint8_t>(2, 0));
}

TEST_CASE("foliage returns lie behind the crown by the configured mean depth", "[sim][foliage]") {
    SimulationConfig c = exactRural();
    const double mean_depth = 0.4;
    c.lidar.foliage_depth = mean_depth;
    const Simulator sim(c);
    const Measurement m = sim.frame(0);
    const std::vector<std::uint8_t>& foliage = sim.world().foliage;

    // Each point's range against the noise-free hit of its ray.
    std::vector<double> depth;
    std::size_t point = 0;
    for (const RayHit& h : m.rays.hits) {
        if (!isReturn(h, c)) continue;
        REQUIRE(point < m.scan.size());
        const double extra = m.scan.points[point++].norm() - h.t;
        if (foliage[static_cast<std::size_t>(h.triangle)]) {
            depth.push_back(extra);
        } else {
            REQUIRE(std::abs(extra) < 1e-9);  // walls, ground, trunks: on the surface
        }
    }
    REQUIRE(point == m.scan.size());
    REQUIRE(depth.size() > 1000);
    CHECK(*std::min_element(depth.begin(), depth.end()) >= 0.0);
    // Exponential: the mean within 4 standard errors, the standard deviation the mean, and
    // e^-2 of the returns deeper than twice the mean.
    const double n = static_cast<double>(depth.size());
    CHECK(std::abs(sim_test::mean(depth) - mean_depth) < 4.0 * mean_depth / std::sqrt(n));
    CHECK(sim_test::stddev(depth) == Approx(mean_depth).epsilon(0.1));
    const auto deep =
        std::count_if(depth.begin(), depth.end(), [&](double d) { return d > 2.0 * mean_depth; });
    CHECK(double(deep) / n == Approx(std::exp(-2.0)).margin(0.02));

    // The ground truth is the crowns' surface: the observed hits are those without foliage.
    const Measurement plain = Simulator(exactRural()).frame(0);
    REQUIRE(plain.observed.size() == m.observed.size());
    for (std::size_t i = 0; i < m.observed.size(); ++i) {
        REQUIRE(plain.observed[i].point == m.observed[i].point);
    }
}

TEST_CASE("rays into foliage pass through at the configured rate", "[sim][foliage]") {
    SimulationConfig c = exactRural();
    const double pass = 0.2;
    c.lidar.foliage_pass = pass;
    const Simulator sim(c);
    const Measurement m = sim.frame(0);
    std::size_t leaves = 0, solid = 0;
    for (const RayHit& h : m.rays.hits) {
        if (!isReturn(h, c)) continue;
        (sim.world().foliage[static_cast<std::size_t>(h.triangle)] ? leaves : solid) += 1;
    }
    REQUIRE(leaves > 1000);
    // Only rays into foliage are lost; the ground truth keeps them all, as it keeps dropouts.
    REQUIRE(m.scan.size() > solid);
    const double passed = 1.0 - double(m.scan.size() - solid) / double(leaves);
    CHECK(std::abs(passed - pass) < 4.0 * std::sqrt(pass * (1.0 - pass) / double(leaves)));
    CHECK(m.observed.size() == leaves + solid);
}
