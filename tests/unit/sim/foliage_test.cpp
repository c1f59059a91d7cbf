// Foliage: the worlds flag the triangles of their tree crowns and bushes.

#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/city_world.hpp"
#include "sim/rural_world.hpp"
#include "sim/wall_world.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

constexpr std::size_t kCrownTriangles = 80;  // an icosphere subdivided once

std::size_t countFoliage(const World& w) {
    return static_cast<std::size_t>(std::count(w.foliage.begin(), w.foliage.end(), 1));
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
