// The doubled-surface figure (eval/doubled_surface.hpp) on meshes whose share follows by hand.

#include <catch2/catch.hpp>

#include <vector>

#include "core/config_node.hpp"
#include "core/error.hpp"
#include "eval/doubled_surface.hpp"

using namespace lidarmesh;

namespace {

// A w x h rectangle at z = height, x from x0, in 1 m cells (two triangles each), normal +z.
TriangleMesh floorRect(double w, double h, double height, double x0 = 0.0) {
    TriangleMesh m;
    const int nx = static_cast<int>(w), ny = static_cast<int>(h);
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= ny; ++j) m.vertices.emplace_back(x0 + w * i / nx, h * j / ny, height);
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            const int a = i * (ny + 1) + j, b = (i + 1) * (ny + 1) + j;
            m.triangles.emplace_back(a, b, b + 1);
            m.triangles.emplace_back(a, b + 1, a + 1);
        }
    }
    return m;
}

// The closed box [lo, hi], outward normals: a 0.2 m thick wall when hi - lo is thin in x.
TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    TriangleMesh m;
    for (int k = 0; k < 8; ++k) {
        m.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                                (k & 4) ? hi.z() : lo.z());
    }
    // Each face's corners counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        m.triangles.emplace_back(f[0], f[1], f[2]);
        m.triangles.emplace_back(f[0], f[2], f[3]);
    }
    return m;
}

MapMetricsConfig dense() {
    MapMetricsConfig c;
    c.ghost_density = 400.0;  // 20 samples per metre of a side
    return c;
}

}  // namespace

TEST_CASE("Doubled surface: a plane alone is not doubled", "[eval][doubled]") {
    const DoubledSurface d = evaluateDoubledSurface(floorRect(10, 10, 0.0), dense());
    CHECK(d.mesh_area == Approx(100.0));
    CHECK(d.samples == 40000);
    CHECK(d.doubled_samples == 0);
    CHECK(d.percent == 0.0);
}

TEST_CASE("Doubled surface: a copy 0.3 m behind half the plane doubles both layers there",
          "[eval][doubled]") {
    // 100 m^2 plane + a 50 m^2 copy 0.3 m below its half x < 5, the same orientation: every
    // point of the copy and of the plane's half above it has a parallel surface 0.3 m away.
    TriangleMesh mesh = floorRect(10, 10, 0.0);
    mesh.append(floorRect(5, 10, -0.3));
    SECTION("a point test: (50 + 50) / 150 of the area") {
        MapMetricsConfig c = dense();
        c.ghost_patch = 0.0;
        const DoubledSurface d = evaluateDoubledSurface(mesh, c);
        CHECK(d.mesh_area == Approx(150.0));
        CHECK(d.percent == Approx(100.0 * 100.0 / 150.0).margin(0.5));
        CHECK(d.doubled_area == Approx(100.0).margin(0.75));
    }
    SECTION("a 0.1 m patch loses a 0.1 m band where the other layer ends") {
        // Plane: [0.1, 4.9] x [0.1, 9.9]; copy: [0.1, 5] x [0.1, 9.9] (the plane goes on).
        const double expected = 100.0 * (4.8 * 9.8 + 4.9 * 9.8) / 150.0;  // 63.37 %
        const DoubledSurface d = evaluateDoubledSurface(mesh, dense());
        CHECK(d.percent == Approx(expected).margin(0.5));
    }
    SECTION("outside [ghost_min, ghost_max] or beyond ghost_angle it does not count") {
        MapMetricsConfig c = dense();
        c.ghost_max = 0.25;
        CHECK(evaluateDoubledSurface(mesh, c).doubled_samples == 0);
        c = dense();
        c.ghost_min = 0.35;
        c.ghost_max = 0.6;
        CHECK(evaluateDoubledSurface(mesh, c).doubled_samples == 0);
    }
    // The same sampling for the same seed.
    CHECK(evaluateDoubledSurface(mesh, dense()).doubled_samples ==
          evaluateDoubledSurface(mesh, dense()).doubled_samples);
}

TEST_CASE("Doubled surface: the two faces of a 0.2 m thin wall are not a ghost",
          "[eval][doubled]") {
    // Front and back 0.2 m apart, parallel but facing away from each other.
    const TriangleMesh wall = box({0, 0, 0}, {0.2, 10, 3});
    const DoubledSurface d = evaluateDoubledSurface(wall, dense());
    CHECK(d.mesh_area == Approx(2 * 30.0 + 2 * 2.0 + 2 * 0.6));
    CHECK(d.samples > 20000);
    CHECK(d.doubled_samples == 0);
    // A ghost of the front face 0.3 m before it (the same orientation, +x) is found: the
    // x = 0.5 face of a box, alone.
    TriangleMesh ghost = wall, sheet = box({0.3, 0, 0}, {0.5, 10, 3});
    sheet.triangles = {{1, 3, 7}, {1, 7, 5}};
    ghost.append(sheet);
    CHECK(evaluateDoubledSurface(ghost, dense()).doubled_area > 50.0);
}

TEST_CASE("Doubled surface: a copy 1 m behind is too far to be a ghost", "[eval][doubled]") {
    TriangleMesh mesh = floorRect(10, 10, 0.0);
    mesh.append(floorRect(10, 10, -1.0));
    CHECK(evaluateDoubledSurface(mesh, dense()).doubled_samples == 0);
    MapMetricsConfig c = dense();
    c.ghost_max = 1.1;
    c.ghost_patch = 0.0;
    CHECK(evaluateDoubledSurface(mesh, c).percent == Approx(100.0).margin(0.1));
}

TEST_CASE("Doubled surface: settings are range-checked and an empty mesh gives zeros",
          "[eval][doubled]") {
    const auto parse = [](const std::string& text) {
        return MapMetricsConfig::fromYaml(ConfigNode::parse(text, "map.yaml"));
    };
    CHECK(parse("ghost_min: 0.2\nghost_max: 0.4\n").ghost_max == 0.4);
    CHECK_THROWS_AS(parse("ghost_min: 0.5\nghost_max: 0.4\n"), ConfigError);
    CHECK_THROWS_AS(parse("ghost_angle: 90\n"), ConfigError);
    CHECK_THROWS_AS(parse("ghost_density: -1\n"), ConfigError);
    CHECK_THROWS_AS(parse("ghost_patch: -0.1\n"), ConfigError);
    const DoubledSurface d = evaluateDoubledSurface(TriangleMesh{}, MapMetricsConfig{});
    CHECK(d.samples == 0);
    CHECK(d.percent == 0.0);
}
