// The simulator's geometry helpers: solids wound outwards, rounded road loops of the right
// length, deterministic random numbers.

#include <cmath>

#include <catch2/catch.hpp>

#include "sim/facade.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/props.hpp"
#include "sim/random.hpp"
#include "sim/road_path.hpp"
#include "sim/units.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {
// The divergence theorem: a closed mesh wound outwards encloses a positive volume.
double signedVolume(const TriangleMesh& m) {
    double v = 0.0;
    for (const auto& t : m.triangles) {
        v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
    }
    return v;
}
}  // namespace

TEST_CASE("closed solids are wound outwards", "[sim][geometry]") {
    TriangleMesh box, cylinder, sphere, car;
    MeshBuilder(box).addBox({1, 2, 3}, {2, 3, 4}, 0.7, true);
    CHECK(signedVolume(box) == Approx(24.0));
    MeshBuilder(cylinder).addCylinderAlong({0, 0, 1}, Eigen::Vector3d::UnitY(), 0.5, 2.0, 64);
    CHECK(signedVolume(cylinder) == Approx(kPi * 0.25 * 2.0).epsilon(0.01));
    MeshBuilder(sphere).addEllipsoid({3, 0, 0}, {1, 2, 3}, 3);
    CHECK(signedVolume(sphere) == Approx(4.0 / 3.0 * kPi * 6.0).epsilon(0.02));
    Rng rng(1);
    car = makeCar(rng);
    CHECK(signedVolume(car) > 4.0);
    CHECK(car.triangles.size() < 150);
}

TEST_CASE("a facade with openings covers its rectangle once, recesses included",
          "[sim][geometry]") {
    // The wall's area seen from outside is the rectangle minus the openings; the panes at the
    // back of the recesses make up the difference, so the projected area is width x height.
    TriangleMesh m;
    MeshBuilder b(m);
    Rng rng(4);
    FacadeStyle style;
    addFacade(b, {0, 0, 0}, Eigen::Vector3d::UnitX(), 20.0, 12.0, style, true, rng);
    m.computeTriangleNormals();
    double facing_out = 0.0;  // area facing -y (outwards), projected on the facade plane
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const auto& t = m.triangles[i];
        const Eigen::Vector3d c =
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        facing_out += -0.5 * c.y();
    }
    CHECK(facing_out == Approx(20.0 * 12.0));
    CHECK_NOTHROW(m.validate("facade"));
}

TEST_CASE("a rounded loop has the length of its offset polygon less the cut corners",
          "[sim][geometry]") {
    // A 100 x 60 rectangle, driven counter-clockwise 2 m right of the edges (outside), corners
    // of radius 7: 2 (104 + 64) - 8 * 7 + 2 pi 7.
    const RoadPath loop = RoadPath::roundedLoop({{0, 0}, {100, 0}, {100, 60}, {0, 60}}, 2.0, 7.0);
    CHECK(loop.closed());
    CHECK(loop.length() == Approx(2 * (104 + 64) - 56 + 2 * kPi * 7).epsilon(1e-4));
    // The loop starts where the first corner's arc does, 7 m before the corner (-2, -2).
    CHECK(loop.position(0.0).x() == Approx(-2.0).margin(1e-9));
    CHECK(loop.position(0.0).y() == Approx(5.0).margin(1e-9));
    // Half-way round that arc it turns left at 1/7 per metre; 20 m after it, it runs straight
    // along the bottom edge, 2 m outside it.
    const double arc = 0.5 * kPi * 7.0;
    CHECK(loop.curvature(0.5 * arc) == Approx(1.0 / 7.0).epsilon(0.02));
    const Eigen::Vector3d p = loop.position(arc + 20.0);
    CHECK(p.x() == Approx(25.0).margin(1e-3));
    CHECK(p.y() == Approx(-2.0).margin(1e-9));
    CHECK(loop.tangent(arc + 20.0).x() == Approx(1.0).margin(1e-9));
    CHECK(loop.curvature(arc + 20.0) == Approx(0.0).margin(1e-9));
    CHECK(loop.left(arc + 20.0).y() == Approx(1.0).margin(1e-9));
}

TEST_CASE("random numbers are fixed by the seed and well distributed", "[sim][geometry]") {
    Rng a(5), b(5), c(6);
    for (int i = 0; i < 10; ++i) REQUIRE(a.normal() == b.normal());
    CHECK(a.uniform() != c.uniform());
    CHECK(deriveSeed(1, kSensorNoiseStream, 0) != deriveSeed(1, kSensorNoiseStream, 1));
    CHECK(deriveSeed(1, kWorldStream) != deriveSeed(2, kWorldStream));
    Rng r(11);
    double sum = 0.0, sq = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        sum += x;
        sq += x * x;
    }
    CHECK(std::abs(sum / n) < 0.01);
    CHECK(std::sqrt(sq / n) == Approx(1.0).epsilon(0.01));
    int low = 0;
    for (int i = 0; i < n; ++i) low += r.uniformInt(0, 3) == 0;
    CHECK(low == Approx(n / 4).epsilon(0.02));
}
