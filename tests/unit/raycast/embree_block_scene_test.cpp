// EmbreeBlockScene: a scene updated block by block or in batches (blocks set, replaced,
// removed, committed in several rounds) returns the same hits as an EmbreeScene built from scratch
// from the union of the blocks it holds at that moment.

#include <map>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "raycast/embree_block_scene.hpp"
#include "raycast/embree_scene.hpp"

using namespace lidarmesh;

namespace {

// A bumpy height field z = h(x, y) over the 1 m square cell (i, j), 4 x 4 quads, lifted by
// `lift` (a replaced block differs in it).
TriangleMesh tile(int i, int j, double lift) {
    TriangleMesh m;
    constexpr int n = 4;
    for (int a = 0; a <= n; ++a) {
        for (int b = 0; b <= n; ++b) {
            const double x = i + double(a) / n, y = j + double(b) / n;
            m.vertices.emplace_back(x, y, lift + 0.3 * std::sin(1.7 * x) * std::cos(1.3 * y));
        }
    }
    for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
            const int v = a * (n + 1) + b;
            m.triangles.emplace_back(v, v + n + 1, v + n + 2);
            m.triangles.emplace_back(v, v + n + 2, v + 1);
        }
    }
    return m;
}

void checkSameHits(const EmbreeBlockScene& blocks, const std::map<unsigned, TriangleMesh>& held) {
    TriangleMesh all;
    for (const auto& [id, mesh] : held) all.append(mesh);
    const EmbreeScene reference(all);
    REQUIRE(blocks.numTriangles() == reference.numTriangles());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 8.5);
    const std::vector<Eigen::Vector3d> origins{{4.0, 4.0, 6.0}};
    std::vector<Eigen::Vector3d> directions;
    for (int k = 0; k < 4000; ++k) directions.emplace_back(u(rng) - 4.0, u(rng) - 4.0, -7.0);
    std::vector<RayHit> a, b;
    blocks.intersect(origins, directions, 0.0, 2.0, a);
    reference.intersect(origins, directions, 0.0, 2.0, b);
    std::size_t hits = 0;
    for (std::size_t k = 0; k < directions.size(); ++k) {
        INFO("ray " << k);
        REQUIRE(a[k].hit() == b[k].hit());
        if (!a[k].hit()) continue;
        ++hits;
        CHECK(std::abs(a[k].t - b[k].t) * directions[k].norm() < 1e-6);
        CHECK(a[k].normal.dot(b[k].normal) > 1.0 - 1e-9);
    }
    if (!held.empty()) CHECK(hits > directions.size() / 2);
}

}  // namespace

TEST_CASE("block scene: updated block by block, it hits as a scene built from scratch",
          "[raycast][blocks]") {
    EmbreeBlockScene scene(Eigen::Vector3d(4.0, 4.0, 0.0));
    std::map<unsigned, TriangleMesh> held;
    auto set = [&](unsigned id, double lift) {
        const TriangleMesh m = tile(static_cast<int>(id % 8), static_cast<int>(id / 8), lift);
        scene.setBlock(id, m);
        held[id] = m;
    };
    // Round 1: an 8 x 8 floor of blocks.
    for (unsigned id = 0; id < 64; ++id) set(id, 0.0);
    scene.commit();
    CHECK(scene.numBlocks() == 64u);
    checkSameHits(scene, held);
    // Round 2: some blocks replaced (raised), some removed.
    for (unsigned id = 0; id < 64; id += 5) set(id, 0.4);
    for (unsigned id = 3; id < 64; id += 7) {
        scene.removeBlock(id);
        held.erase(id);
    }
    CHECK(scene.pendingBlocks() > 0u);
    scene.commit();
    CHECK(scene.pendingBlocks() == 0u);
    checkSameHits(scene, held);
    // Round 3: removed ids come back, an empty mesh removes a block.
    for (unsigned id = 3; id < 64; id += 14) set(id, -0.2);
    scene.setBlock(1, TriangleMesh{});
    held.erase(1);
    scene.commit();
    CHECK(!scene.contains(1));
    checkSameHits(scene, held);
    // Everything removed: nothing is hit.
    for (const auto& [id, mesh] : held) scene.removeBlock(id);
    held.clear();
    scene.commit();
    CHECK(scene.numTriangles() == 0u);
    checkSameHits(scene, held);
}

TEST_CASE("block scene: blocks set in one batch hit as a scene built from scratch",
          "[raycast][blocks]") {
    EmbreeBlockScene scene(Eigen::Vector3d(4.0, 4.0, 0.0));
    std::map<unsigned, TriangleMesh> held;
    auto batch = [&](const std::vector<std::pair<unsigned, double>>& lifts) {
        std::vector<TriangleMesh> meshes;
        for (const auto& [id, lift] : lifts) {
            meshes.push_back(tile(static_cast<int>(id % 8), static_cast<int>(id / 8), lift));
        }
        std::vector<std::pair<unsigned, const TriangleMesh*>> blocks;
        for (std::size_t i = 0; i < lifts.size(); ++i) {
            blocks.emplace_back(lifts[i].first, &meshes[i]);
            held[lifts[i].first] = meshes[i];
        }
        scene.setBlocks(blocks);
        scene.commit();
    };
    // Ascending new ids: the scene's block table grows with each block of the batch, and
    // each block still gets its own buffers and planes.
    std::vector<std::pair<unsigned, double>> floor;
    for (unsigned id = 0; id < 64; ++id) floor.emplace_back(id, 0.0);
    batch(floor);
    CHECK(scene.numBlocks() == 64u);
    checkSameHits(scene, held);
    // Replaced blocks and, in the same batch, an empty mesh that removes one.
    const TriangleMesh none;
    std::vector<std::pair<unsigned, double>> raised;
    for (unsigned id = 0; id < 64; id += 3) raised.emplace_back(id, 0.4);
    batch(raised);
    scene.setBlocks({{5, &none}});
    held.erase(5);
    scene.commit();
    CHECK(!scene.contains(5));
    checkSameHits(scene, held);
}

TEST_CASE("block scene: with vertex normals a hit reports the normal interpolated there",
          "[raycast][embree]") {
    // One triangle in z = 0 (wound up) whose corners carry three different unit normals.
    TriangleMesh m;
    m.vertices = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
    m.triangles = {{0, 1, 2}};
    const Eigen::Vector3d n0 = Eigen::Vector3d(0.3, 0.0, 1.0).normalized();
    const Eigen::Vector3d n1 = Eigen::Vector3d(0.0, 0.3, 1.0).normalized();
    const Eigen::Vector3d n2 = Eigen::Vector3d(-0.2, -0.2, 1.0).normalized();
    EmbreeBlockScene facet, smooth;
    facet.setBlock(0, m);
    m.vertex_normals = {n0, n1, n2};
    smooth.setBlock(0, m);
    facet.commit();
    smooth.commit();
    // Straight down onto points of known barycentric coordinates (u on v1, v on v2).
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{
             {0.0, 0.0}, {0.98, 0.01}, {0.01, 0.98}, {0.25, 0.25}, {0.6, 0.1}}) {
        INFO("u " << u << " v " << v);
        const Eigen::Vector3d origin(u + 1e-3, v + 1e-3, 2.0);
        std::vector<RayHit> a, b;
        facet.intersect({origin}, {Eigen::Vector3d(0.0, 0.0, -1.0)}, 0.0, 5.0, a);
        smooth.intersect({origin}, {Eigen::Vector3d(0.0, 0.0, -1.0)}, 0.0, 5.0, b);
        REQUIRE(a[0].hit());
        REQUIRE(b[0].hit());
        CHECK(a[0].normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
        CHECK(std::abs(b[0].t - a[0].t) < 1e-9);  // the distance is still the plane's
        const double uu = u + 1e-3, vv = v + 1e-3;
        const Eigen::Vector3d expected = ((1.0 - uu - vv) * n0 + uu * n1 + vv * n2).normalized();
        CHECK((b[0].normal - expected).norm() < 1e-5);
    }
}
