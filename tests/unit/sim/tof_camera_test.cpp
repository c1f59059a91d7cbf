// The ToF camera: an organised image, distance noise proportional to the distance, and flying
// pixels only where the depth jumps.

#include <cmath>

#include <catch2/catch.hpp>

#include "sim/frame_scene.hpp"
#include "sim/tof_camera.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {
const PoseAtTime kStill = [](double) { return SE3::identity(); };
}

TEST_CASE("a ToF frame of a wall is organised and exact without noise", "[sim][tof]") {
    const EmbreeScene scene(sim_test::wallAt(1.3, 5.0));
    TofConfig c;
    c.relative_noise = 0.0;
    const TofCamera camera(c);
    Rng rng(1);
    Measurement m;
    camera.measure(FrameScene(scene), kStill, 0.0, rng, m);
    REQUIRE(m.scan.isOrganised());
    CHECK(m.scan.width == 176);
    CHECK(m.scan.height == 144);
    CHECK(m.scan.size() == 176u * 144u);  // the wall fills the view
    for (std::size_t i = 0; i < m.scan.size(); ++i) {
        REQUIRE(m.scan.pixels[i] == static_cast<int>(i));
        REQUIRE(std::abs(m.scan.points[i].x() - 1.3) < 1e-9);
    }
    // Pixel (0, 0) looks up and to the left (+y, +z); the last pixel down and to the right.
    CHECK(m.scan.points.front().y() > 0.0);
    CHECK(m.scan.points.front().z() > 0.0);
    CHECK(m.scan.points.back().y() < 0.0);
    CHECK(m.scan.points.back().z() < 0.0);
    // The field of view: the corner pixels' centres are just inside +-21.8 deg.
    const double half_h = std::atan2(m.scan.points.front().y(), m.scan.points.front().x());
    CHECK(half_h == Approx(21.8 * M_PI / 180.0).epsilon(0.01));
}

TEST_CASE("ToF distance noise is the configured fraction of the distance", "[sim][tof]") {
    const EmbreeScene scene(sim_test::wallAt(1.3, 5.0));
    TofConfig c;
    c.relative_noise = 0.01;
    const TofCamera camera(c);
    Rng rng(9);
    std::vector<double> relative;
    Measurement m;
    for (int frame = 0; frame < 2; ++frame) {
        camera.measure(FrameScene(scene), kStill, 0.0, rng, m);
        for (const auto& p : m.scan.points) {
            const double truth = 1.3 / p.normalized().x();
            relative.push_back(p.norm() / truth - 1.0);
        }
    }
    REQUIRE(relative.size() == 2u * 176u * 144u);
    CHECK(std::abs(sim_test::stddev(relative) / 0.01 - 1.0) < 0.03);
    CHECK(std::abs(sim_test::mean(relative)) < 1e-4);
}

TEST_CASE("flying pixels appear at depth edges only", "[sim][tof]") {
    // A board at 1 m covering the left half of the view, in front of a wall at 2 m.
    TriangleMesh mesh = sim_test::wallAt(2.0, 5.0);
    mesh.append(
        sim_test::quadMesh({1.0, 2.0, -2.0}, {1.0, 0.0, -2.0}, {1.0, 0.0, 2.0}, {1.0, 2.0, 2.0}));
    const EmbreeScene scene(mesh);
    TofConfig c;
    c.relative_noise = 0.0;
    c.flying_pixels = 1.0;
    Rng rng(5);
    Measurement m;
    TofCamera(c).measure(FrameScene(scene), kStill, 0.0, rng, m);
    std::size_t flying = 0;
    for (std::size_t i = 0; i < m.scan.size(); ++i) {
        const double x = m.scan.points[i].x();
        const bool on_surface = std::abs(x - 1.0) < 1e-9 || std::abs(x - 2.0) < 1e-9;
        if (on_surface) continue;
        ++flying;
        // Between the two surfaces, in the columns beside the board's edge (y = 0).
        CHECK(x > 1.0);
        CHECK(x < 2.0);
        const int u = m.scan.pixels[i] % m.scan.width;
        CHECK(std::abs(u - m.scan.width / 2) <= 1);
    }
    CHECK(flying >= 144u);  // at least one column of edge pixels

    c.flying_pixels = 0.0;
    TofCamera(c).measure(FrameScene(scene), kStill, 0.0, rng, m);
    for (const auto& p : m.scan.points) {
        REQUIRE((std::abs(p.x() - 1.0) < 1e-9 || std::abs(p.x() - 2.0) < 1e-9));
    }
}
