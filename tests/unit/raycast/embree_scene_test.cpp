// EmbreeScene against analytic answers and a brute-force double-precision reference.

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "raycast/embree_scene.hpp"

using namespace lidarmesh;

namespace {

TriangleMesh quad(const Eigen::Vector3d& corner, const Eigen::Vector3d& u,
                  const Eigen::Vector3d& v) {
    TriangleMesh m;
    m.vertices = {corner, corner + u, corner + u + v, corner + v};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

// Möller and Trumbore, "Fast, minimum storage ray/triangle intersection" (1997), in double.
// Returns t, or -1; `margin` is the smallest barycentric coordinate of the hit.
double mollerTrumbore(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* margin) {
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) return -1.0;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) return -1.0;
    const double t = e2.dot(q) / det;
    *margin = std::min({u, v, 1.0 - u - v});
    return t;
}

}  // namespace

TEST_CASE("a ray onto a triangle returns the exact distance and the wound normal", "[raycast]") {
    // The plane x = 3.25, wound so that its normal points to -x (towards the origin).
    const TriangleMesh wall = quad({3.25, -2.0, -2.0}, {0.0, 0.0, 4.0}, {0.0, 4.0, 0.0});
    const EmbreeScene scene(wall);
    REQUIRE(scene.numTriangles() == 2);

    std::vector<RayHit> hits;
    const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.3, -0.2).normalized();
    scene.intersect({Eigen::Vector3d::Zero()}, {d}, 0.0, 100.0, hits);
    REQUIRE(hits.size() == 1);
    REQUIRE(hits[0].hit());
    CHECK(hits[0].t == Approx(3.25 / d.x()).epsilon(1e-12));
    CHECK((hits[0].normal - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm() < 1e-12);

    // Directions need not be unit: t is in units of |direction|.
    scene.intersect({Eigen::Vector3d::Zero()}, {Eigen::Vector3d(2.0, 0.0, 0.0)}, 0.0, 100.0, hits);
    CHECK(hits[0].t == Approx(1.625).epsilon(1e-12));
}

TEST_CASE("distances stay exact far from the origin", "[raycast]") {
    // A kilometre-scale scene: float alone would be off by millimetres here.
    const Eigen::Vector3d far(5123.4, -3777.7, 211.1);
    TriangleMesh mesh =
        quad(far + Eigen::Vector3d(10.0, -5.0, -5.0), {0.0, 10.0, 0.0}, {0.0, 0.0, 10.0});
    mesh.append(quad(Eigen::Vector3d(-5123.4, 0.0, 0.0), {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}));
    const EmbreeScene scene(mesh);
    std::vector<RayHit> hits;
    scene.intersect({far}, {Eigen::Vector3d(1.0, 0.01, 0.02)}, 0.0, 1e3, hits);
    REQUIRE(hits[0].hit());
    CHECK(std::abs(hits[0].t - 10.0) < 1e-9);
    CHECK((hits[0].normal - Eigen::Vector3d(1.0, 0.0, 0.0)).norm() < 1e-12);
}

TEST_CASE("misses, ray segments and an empty scene return no hit", "[raycast]") {
    const EmbreeScene scene(quad({2.0, -1.0, -1.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, 2.0}));
    std::vector<RayHit> hits;
    const std::vector<Eigen::Vector3d> dirs = {{-1.0, 0.0, 0.0},       // away from the quad
                                               {1.0, 5.0, 0.0},        // beside it
                                               {1.0, 0.0, 0.0},        // hits at t = 2 ...
                                               {0.0, 0.0, 0.0}};       // no direction, no ray
    scene.intersect({Eigen::Vector3d::Zero()}, dirs, 0.0, 1.5, hits);  // ... but t_far = 1.5
    for (const RayHit& h : hits) {
        CHECK_FALSE(h.hit());
        CHECK(h.t == -1.0);
    }
    scene.intersect({Eigen::Vector3d::Zero()}, dirs, 2.5, 10.0, hits);  // t_near past the quad
    CHECK_FALSE(hits[2].hit());

    const EmbreeScene empty{TriangleMesh{}};
    CHECK(empty.numTriangles() == 0);
    empty.intersect({Eigen::Vector3d::Zero()}, dirs, 0.0, 10.0, hits);
    REQUIRE(hits.size() == dirs.size());
    CHECK_FALSE(hits[2].hit());

    CHECK_THROWS_AS(
        scene.intersect({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, dirs, 0.0, 1.0, hits),
        DataError);
}

TEST_CASE("100k rays agree with brute-force Moller-Trumbore, shared or per-ray origins",
          "[raycast]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    auto randomPoint = [&](double s) {
        return Eigen::Vector3d(s * unit(rng), s * unit(rng), s * unit(rng));
    };

    TriangleMesh mesh;
    for (int i = 0; i < 150; ++i) {
        const Eigen::Vector3d c = randomPoint(1.0);
        const int base = static_cast<int>(mesh.vertices.size());
        for (int k = 0; k < 3; ++k) mesh.vertices.push_back(c + randomPoint(0.4));
        mesh.triangles.emplace_back(base, base + 1, base + 2);
    }
    const EmbreeScene scene(mesh);

    const std::size_t n = 100000;
    std::vector<Eigen::Vector3d> origins(n), directions(n);
    for (std::size_t i = 0; i < n; ++i) {
        origins[i] = randomPoint(2.0);
        directions[i] = randomPoint(1.0);  // not unit length
    }
    std::vector<RayHit> hits;
    const double t_far = 3.0;
    scene.intersect(origins, directions, 0.0, t_far, hits);

    std::size_t hit_count = 0, disagreements = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double best = -1.0, best_margin = 0.0;
        int best_triangle = -1;
        for (std::size_t j = 0; j < mesh.triangles.size(); ++j) {
            const auto& tri = mesh.triangles[j];
            double margin = 0.0;
            const double t = mollerTrumbore(origins[i], directions[i], mesh.vertices[tri[0]],
                                            mesh.vertices[tri[1]], mesh.vertices[tri[2]], &margin);
            if (t >= 0.0 && t <= t_far && (best < 0.0 || t < best)) {
                best = t;
                best_margin = margin;
                best_triangle = static_cast<int>(j);
            }
        }
        if (best_triangle >= 0) ++hit_count;
        const bool agree = hits[i].triangle == best_triangle &&
                           (best_triangle < 0 || std::abs(hits[i].t - best) < 1e-9);
        if (!agree) {
            ++disagreements;
            // Float traversal may only differ from the double reference on a triangle's edge.
            CHECK(best_margin < 1e-5);
        }
    }
    CHECK(hit_count > n / 10);
    CHECK(disagreements < n / 10000);

    // One shared origin gives the same hits as that origin repeated per ray.
    const std::vector<Eigen::Vector3d> repeated(n, origins[0]);
    std::vector<RayHit> shared_hits, repeated_hits;
    scene.intersect({origins[0]}, directions, 0.0, t_far, shared_hits);
    scene.intersect(repeated, directions, 0.0, t_far, repeated_hits);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (shared_hits[i].triangle != repeated_hits[i].triangle ||
            shared_hits[i].t != repeated_hits[i].t) {
            ++differ;
        }
    }
    CHECK(differ == 0);
}

TEST_CASE("scenes move without losing their BVH", "[raycast]") {
    EmbreeScene a(quad({1.0, -1.0, -1.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, 2.0}));
    EmbreeScene b = std::move(a);
    std::vector<RayHit> hits;
    b.intersect({Eigen::Vector3d::Zero()}, {Eigen::Vector3d::UnitX()}, 0.0, 10.0, hits);
    CHECK(hits[0].t == Approx(1.0));
}
