// The procedural worlds: valid meshes of a moderate size, the same for the same seed, and
// configurations checked before anything is built.

#include <catch2/catch.hpp>

#include "core/config_node.hpp"
#include "core/error.hpp"
#include "sim/city_world.hpp"
#include "sim/rural_world.hpp"
#include "sim/simulation_config.hpp"
#include "sim/wall_world.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {
bool sameMesh(const TriangleMesh& a, const TriangleMesh& b) {
    return a.vertices == b.vertices && a.triangles == b.triangles;
}
}  // namespace

TEST_CASE("the city is a valid mesh of a few 100k triangles, fixed by its seed", "[sim][world]") {
    const World city = buildCityWorld(CityConfig{}, 1);
    CHECK(city.name == "city");
    CHECK_NOTHROW(city.static_mesh.validate("city"));
    CHECK(city.static_mesh.triangles.size() > 100000);
    CHECK(city.static_mesh.triangles.size() < 500000);
    CHECK(city.moving.empty());
    CHECK(sameMesh(city.static_mesh, buildCityWorld(CityConfig{}, 1).static_mesh));
    CHECK_FALSE(sameMesh(city.static_mesh, buildCityWorld(CityConfig{}, 2).static_mesh));

    // Moving cars leave the static world as it was.
    CityConfig busy;
    busy.moving_cars = 5;
    const World with_cars = buildCityWorld(busy, 1);
    CHECK(with_cars.moving.size() == 5);
    CHECK(sameMesh(city.static_mesh, with_cars.static_mesh));
    const TriangleMesh at0 = with_cars.movingMeshAt(0.0), at1 = with_cars.movingMeshAt(1.0);
    REQUIRE(at0.vertices.size() == at1.vertices.size());
    // In one second a car at 8 m/s moves 8 m.
    CHECK((at0.vertices[0] - at1.vertices[0]).norm() == Approx(8.0).margin(0.5));
}

TEST_CASE("the rural road and the wall are valid meshes", "[sim][world]") {
    const World rural = buildRuralWorld(RuralConfig{}, 1);
    CHECK_NOTHROW(rural.static_mesh.validate("rural"));
    CHECK(rural.static_mesh.triangles.size() > 50000);
    CHECK(rural.static_mesh.triangles.size() < 500000);
    REQUIRE(rural.route);
    CHECK_FALSE(rural.route->closed());
    CHECK(rural.route->length() == Approx(3000.0).epsilon(0.01));

    const World wall = buildWallWorld(WallConfig{}, 1);
    REQUIRE(wall.static_mesh.triangles.size() == 2);
    TriangleMesh m = wall.static_mesh;
    m.computeTriangleNormals();
    CHECK((m.triangle_normals[0] - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);  // faces the sensor
    CHECK_FALSE(wall.route);
}

TEST_CASE("simulation configurations are checked with the key and line at fault", "[sim][config]") {
    auto parse = [](const std::string& yaml) {
        return readSimulationConfig(ConfigNode::parse(yaml, "sim.yaml"));
    };
    CHECK(parse("world: rural\nframes: 10\n").world == "rural");
    auto fails = [&](const std::string& yaml, const std::string& says) {
        INFO(yaml);
        try {
            parse(yaml);
            FAIL("no error");
        } catch (const ConfigError& e) {
            CHECK(std::string(e.what()).find(says) != std::string::npos);
        }
    };
    fails("world: moon\n", "valid values: city, rural, wall");
    fails("frames: 0\n", "sim.yaml:1: key 'frames'");
    fails("lidar:\n  range_noise: -0.1\n", "sim.yaml:2: key 'lidar.range_noise'");
    fails("city:\n  blocks: 3\n", "unknown key");
    fails("sensor: tof\nlidar:\n  motion_distortion: true\n", "global shutter");
    fails("rural:\n  min_curve_radius: 50\n", "fold over");
    fails("ground_truth:\n  spacing: 0.5\n  cell: 0.1\n", "ground_truth.cell");
}
