// city.clutter: small objects on the sidewalks within 2 m of the curbs, as many as configured,
// clear of each other, seen by the LiDAR a few metres away; none at all when it is 0.

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/city_world.hpp"
#include "sim/simulator.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

struct Box {
    Eigen::Vector3d lo, hi;
};

Box boundsOf(const TriangleMesh& mesh, const TriangleRange& r) {
    Box b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
    for (std::size_t t = r.first; t < r.end; ++t) {
        for (int k = 0; k < 3; ++k) {
            b.lo = b.lo.cwiseMin(mesh.vertices[mesh.triangles[t][k]]);
            b.hi = b.hi.cwiseMax(mesh.vertices[mesh.triangles[t][k]]);
        }
    }
    return b;
}

// How far (x, y) is inside the curbs of its block (negative: in the street).
double insideCurb(const CityConfig& c, double x, double y) {
    const double half = 0.5 * c.street_width;
    const double bx = std::floor(x / c.block_length) * c.block_length;
    const double by = std::floor(y / c.block_depth) * c.block_depth;
    return std::min({x - (bx + half), (bx + c.block_length - half) - x, y - (by + half),
                     (by + c.block_depth - half) - y});
}

// The objects per block side that city.clutter asks for, over the 5 x 5 blocks.
int expectedObjects(const CityConfig& c) {
    const double along_x = c.block_length - c.street_width;
    const double along_y = c.block_depth - c.street_width;
    return 25 * 2 *
           static_cast<int>(std::lround(c.clutter * along_x / 100.0) +
                            std::lround(c.clutter * along_y / 100.0));
}

}  // namespace

TEST_CASE("clutter stands on the sidewalks by the curbs, as many as configured", "[sim][clutter]") {
    CityConfig c;
    c.clutter = 10.0;
    const World city = buildCityWorld(c, 1);
    const World plain = buildCityWorld(CityConfig{}, 1);
    CHECK(plain.clutter.empty());

    // The city with clutter is the city without it, and the clutter's triangles after it.
    const TriangleMesh &m = city.static_mesh, &p = plain.static_mesh;
    REQUIRE(m.triangles.size() > p.triangles.size());
    CHECK(std::equal(p.vertices.begin(), p.vertices.end(), m.vertices.begin()));
    CHECK(std::equal(p.triangles.begin(), p.triangles.end(), m.triangles.begin()));
    CHECK(std::equal(plain.foliage.begin(), plain.foliage.end(), city.foliage.begin()));
    CHECK(city.foliage.size() == m.triangles.size());
    REQUIRE_FALSE(city.clutter.empty());
    CHECK(city.clutter.front().first == p.triangles.size());
    CHECK(city.clutter.back().end == m.triangles.size());

    // Nearly all the objects asked for find a free spot.
    const int expected = expectedObjects(c);
    CHECK(city.clutter.size() <= static_cast<std::size_t>(expected));
    CHECK(double(city.clutter.size()) > 0.95 * expected);

    std::vector<Box> boxes;
    for (std::size_t k = 0; k < city.clutter.size(); ++k) {
        const TriangleRange& r = city.clutter[k];
        if (k > 0) REQUIRE(r.first == city.clutter[k - 1].end);
        REQUIRE(r.end > r.first);
        const Box b = boundsOf(m, r);
        INFO("object " << k << " at " << b.lo.transpose());
        // Standing on the sidewalk, 0.3 to 1.2 m, within [0.3, 2] m of its block's curb.
        REQUIRE(b.lo.z() == Approx(c.curb_height));
        const Eigen::Vector3d size = b.hi - b.lo;
        REQUIRE(size.maxCoeff() >= 0.3);
        REQUIRE(size.maxCoeff() <= 1.2 + 1e-9);
        for (const double x : {b.lo.x(), b.hi.x()}) {
            for (const double y : {b.lo.y(), b.hi.y()}) {
                REQUIRE(insideCurb(c, x, y) >= 0.3 - 1e-9);
                REQUIRE(insideCurb(c, x, y) <= 2.0 + 1e-9);
            }
        }
        boxes.push_back(b);
    }
    // No two objects overlap.
    for (std::size_t a = 0; a < boxes.size(); ++a) {
        for (std::size_t b = a + 1; b < boxes.size(); ++b) {
            const bool apart =
                (boxes[a].hi.head<2>().array() < boxes[b].lo.head<2>().array()).any() ||
                (boxes[b].hi.head<2>().array() < boxes[a].lo.head<2>().array()).any();
            REQUIRE(apart);
        }
    }
}

TEST_CASE("the LiDAR sees the clutter by the road, and none without it", "[sim][clutter]") {
    auto clutterSeen = [](double clutter, std::size_t* objects) {
        SimulationConfig c = sim_test::quickCity(1);
        c.city.clutter = clutter;
        const Simulator sim(c);
        const Measurement m = sim.frame(0);
        const std::vector<TriangleRange>& ranges = sim.world().clutter;
        const std::size_t first =
            ranges.empty() ? sim.world().static_mesh.triangles.size() : ranges.front().first;
        std::set<std::size_t> hit_objects;
        std::size_t points = 0;
        for (std::size_t k = 0; k < m.rays.hits.size(); ++k) {
            const RayHit& h = m.rays.hits[k];
            if (!h.hit() || m.rays.moving[k] || static_cast<std::size_t>(h.triangle) < first) {
                continue;
            }
            ++points;
            const auto it =
                std::upper_bound(ranges.begin(), ranges.end(), static_cast<std::size_t>(h.triangle),
                                 [](std::size_t t, const TriangleRange& r) { return t < r.end; });
            REQUIRE(it != ranges.end());
            hit_objects.insert(static_cast<std::size_t>(it - ranges.begin()));
        }
        *objects = hit_objects.size();
        return points;
    };
    std::size_t objects = 0;
    CHECK(clutterSeen(0.0, &objects) == 0);
    CHECK(objects == 0);
    // One frame of 10 per 100 m: a few objects along the street, a few hundred points on them.
    CHECK(clutterSeen(10.0, &objects) > 200);
    CHECK(objects >= 5);
}
