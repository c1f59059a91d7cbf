// map: {type: tsdf_blocks} in the simulated box room (room_scans.hpp): the blocks re-meshed
// scan by scan give the mesh a full extraction of the same TSDF gives; the mesh lies within a
// voxel of the walls, covers what was seen, with normals to free space and no doubled wall;
// the result does not depend on the thread count; mesh_max_error decimates the mesh within
// its bound; the target is a committed ray-cast scene
// that hits the walls; the configuration is checked key by key.

#include <algorithm>
#include <map>
#include <tuple>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/kdtree.hpp"
#include "fusion/mesh_decimation.hpp"
#include "maps/block_mesh_map.hpp"
#include "raycast/ray_caster.hpp"
#include "unit/maps/room_scans.hpp"

using namespace lidarmesh;
using namespace lidarmesh::room_test;

namespace {

std::unique_ptr<BlockMeshMap> makeMap(const std::string& yaml) {
    auto map = mapRegistry().create(ConfigNode::parse(yaml, "map.yaml"));
    auto* blocks = dynamic_cast<BlockMeshMap*>(map.get());
    REQUIRE(blocks != nullptr);
    map.release();
    return std::unique_ptr<BlockMeshMap>(blocks);
}

std::unique_ptr<BlockMeshMap> buildMap(const std::string& yaml, const RoomScans& data) {
    auto map = makeMap(yaml);
    for (std::size_t i = 0; i < data.scans.size(); ++i)
        map->integrate(data.scans[i], data.poses[i]);
    return map;
}

// Largest distance from a vertex of `a` to the nearest vertex of `b`.
double farthestVertex(const TriangleMesh& a, const TriangleMesh& b) {
    const KdTree3d tree(b.vertices);
    double worst = 0.0;
    for (const auto& v : a.vertices) {
        std::size_t index;
        double d2;
        tree.nearest(v, index, d2);
        worst = std::max(worst, std::sqrt(d2));
    }
    return worst;
}

}  // namespace

TEST_CASE("tsdf_blocks: the blocks re-meshed scan by scan equal a full extraction",
          "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(1);
    // Holes filled from the neighbours, a block reads one sample more each way: its changes
    // reach one block farther.
    for (const std::string yaml : {"type: tsdf_blocks\n", "type: tsdf_blocks\nfill_holes: 2\n"}) {
        INFO(yaml);
        const auto map = buildMap(yaml, data);
        const TriangleMesh incremental = *map->mesh();
        const TriangleMesh full = map->extractAll();
        REQUIRE(incremental.triangles.size() > 10000);
        CHECK(incremental.triangles.size() == full.triangles.size());
        CHECK(incremental.vertices.size() == full.vertices.size());
        CHECK(farthestVertex(incremental, full) < 1e-3);
        CHECK(farthestVertex(full, incremental) < 1e-3);
    }
}

TEST_CASE(
    "tsdf_blocks: with a re-mesh tolerance or blocks beyond the window the mesh after "
    "finish() is exact",
    "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(1);
    // Blocks left pending: changed under the tolerance, or due beyond target_range (the room
    // reaches 4.5 m from the path).
    for (const std::string yaml : {"type: tsdf_blocks\nremesh_tolerance: 0.05\n",
                                   "type: tsdf_blocks\ntarget_range: 2.0\nscene_chunk: 1\n"}) {
        INFO(yaml);
        const auto map = buildMap(yaml, data);
        const auto stats = map->statistics();
        const std::map<std::string, double> s(stats.begin(), stats.end());
        INFO("blocks pending before finish(): " << s.at("blocks_pending"));
        CHECK(s.at("blocks_pending") > 0.0);
        map->finish();
        const TriangleMesh incremental = *map->mesh();
        const TriangleMesh full = map->extractAll();
        CHECK(incremental.triangles.size() == full.triangles.size());
        CHECK(farthestVertex(incremental, full) < 1e-3);
        CHECK(farthestVertex(full, incremental) < 1e-3);
    }
}

TEST_CASE("tsdf_blocks: the mesh of a box room is within a voxel of its walls, and single",
          "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(1);
    const auto map = buildMap("type: tsdf_blocks\n", data);
    const TriangleMesh mesh = *map->mesh();
    std::vector<double> error;
    for (const auto& v : mesh.vertices) error.push_back(wallDistance(v));
    CHECK(*std::max_element(error.begin(), error.end()) < 0.1);
    // Complete: the observed surface is within a voxel of a mesh vertex.
    const KdTree3d tree(mesh.vertices);
    std::size_t near = 0, total = 0;
    for (std::size_t i = 0; i < data.observed.size(); i += 7, ++total) {
        std::size_t index;
        double d2;
        tree.nearest(data.observed[i], index, d2);
        if (d2 < 0.1 * 0.1) ++near;
    }
    INFO("observed points within a voxel of the mesh: " << 100.0 * near / total << " %");
    CHECK(double(near) / double(total) > 0.97);
    // Normals face the room's inside, and the blocks are welded: every edge of the mesh is
    // shared by at most two triangles (a wall doubled at a block face would give more).
    std::size_t inward = 0;
    std::map<std::pair<int, int>, int> edge_use;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        wallDistance(mesh.vertices[mesh.triangles[t][0]], &n);
        if (mesh.triangle_normals[t].dot(n) > 0.0) ++inward;
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
            ++edge_use[{std::min(a, b), std::max(a, b)}];
        }
    }
    CHECK(double(inward) / double(mesh.triangles.size()) > 0.99);
    int most = 0;
    std::size_t boundary = 0;
    for (const auto& [edge, uses] : edge_use) {
        most = std::max(most, uses);
        if (uses == 1) ++boundary;
    }
    CHECK(most <= 2);
    // Holes only where the room was not seen: a small share of open edges.
    CHECK(double(boundary) / double(edge_use.size()) < 0.05);
}

TEST_CASE("tsdf_blocks: one and two threads (integration, re-meshing) give the same mesh",
          "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(2);
    const TriangleMesh one = *buildMap("type: tsdf_blocks\nthreads: 1\n", data)->mesh();
    const TriangleMesh two = *buildMap("type: tsdf_blocks\nthreads: 2\n", data)->mesh();
    REQUIRE(one.vertices.size() == two.vertices.size());
    REQUIRE(one.triangles.size() == two.triangles.size());
    CHECK(one.vertices == two.vertices);
    CHECK(one.triangles == two.triangles);
}

TEST_CASE("tsdf_blocks: with mesh_max_error the mesh is decimated within that distance",
          "[maps][tsdf_blocks][decimation]") {
    const RoomScans data = roomScans(1);
    const auto full = buildMap("type: tsdf_blocks\n", data)->mesh();
    const auto compact = buildMap("type: tsdf_blocks\nmesh_max_error: 0.02\n", data)->mesh();
    REQUIRE(full);
    REQUIRE(compact);
    // The room's flat walls need far fewer triangles than one per cell.
    CHECK(compact->triangles.size() < full->triangles.size() / 2);
    CHECK(std::max(sampledDistance(*full, *compact, 0.1), sampledDistance(*compact, *full, 0.1)) <=
          0.02);
    CHECK(compact->vertex_normals.size() == compact->vertices.size());
}

TEST_CASE("tsdf_blocks: with async the target is one scan behind and the mesh is the same",
          "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(3);
    const std::string yaml = "type: tsdf_blocks\ntarget_range: 3.0\nscene_chunk: 1\n";
    auto sync = makeMap(yaml);
    auto async = makeMap(yaml + "async: true\n");
    std::vector<Eigen::Vector3d> directions;
    for (int k = 0; k < 300; ++k) {
        const double a = 0.021 * k;
        directions.emplace_back(std::cos(a), std::sin(a), 0.3 * std::sin(5.0 * a));
    }
    auto statistic = [](const Map& map, const std::string& name) {
        for (const auto& [key, value] : map.statistics()) {
            if (key == name) return value;
        }
        FAIL("no statistic " << name);
        return 0.0;
    };
    std::vector<RayHit> expected;  // from the synchronous target after the previous scan
    for (std::size_t i = 0; i < data.scans.size(); ++i) {
        INFO("scan " << i);
        async->integrate(data.scans[i], data.poses[i]);
        CHECK(statistic(*async, "mesh_latency_scans") == 1.0);
        const RegistrationTarget target = async->target();
        if (i == 0) {
            CHECK_FALSE(target.has(TargetKind::RayScene));  // nothing meshed yet
        } else {
            // The scene holds scans 0..i-1, exactly as the synchronous map had it then.
            REQUIRE(target.has(TargetKind::RayScene));
            std::vector<RayHit> hits;
            target.ray_scene->intersect({data.poses[i].translation()}, directions, 0.0, 10.0, hits);
            REQUIRE(hits.size() == expected.size());
            std::size_t hit = 0;
            for (std::size_t k = 0; k < hits.size(); ++k) {
                REQUIRE(hits[k].hit() == expected[k].hit());
                if (!hits[k].hit()) continue;
                ++hit;
                CHECK(std::abs(hits[k].t - expected[k].t) < 1e-9);
            }
            CHECK(hit > 30u);  // the walls within target_range
        }
        sync->integrate(data.scans[i], data.poses[i]);
        CHECK(statistic(*sync, "mesh_latency_scans") == 0.0);
        if (i + 1 < data.scans.size()) {
            sync->target().ray_scene->intersect({data.poses[i + 1].translation()}, directions, 0.0,
                                                10.0, expected);
        }
    }
    sync->finish();
    async->finish();
    CHECK(statistic(*async, "mesh_latency_scans") == 0.0);
    const TriangleMesh a = *async->mesh(), b = *sync->mesh();
    REQUIRE(a.vertices.size() == b.vertices.size());
    REQUIRE(a.triangles.size() == b.triangles.size());
    CHECK(a.vertices == b.vertices);
    CHECK(a.triangles == b.triangles);
}

TEST_CASE("tsdf_blocks: the target is the committed scene, with the last scan in it",
          "[maps][tsdf_blocks]") {
    const RoomScans data = roomScans(1);
    auto map = makeMap("type: tsdf_blocks\ntarget_range: 5.0\nscene_chunk: 1\n");
    CHECK(map->provides() == std::vector<TargetKind>{TargetKind::RayScene});
    CHECK_FALSE(map->target().has(TargetKind::RayScene));
    std::uint64_t version = 0;
    for (std::size_t i = 0; i < data.scans.size(); ++i) {
        map->integrate(data.scans[i], data.poses[i]);
        const RegistrationTarget target = map->target();
        // Latency 0: right after integrate() the scan is in the target.
        REQUIRE(target.has(TargetKind::RayScene));
        CHECK(target.version > version);
        version = target.version;
    }
    // Rays from the last pose hit the walls where they are.
    const Eigen::Vector3d origin = data.poses.back().translation();
    std::vector<Eigen::Vector3d> directions;
    for (int k = 0; k < 200; ++k) {
        const double a = 0.0314 * k;
        directions.emplace_back(std::cos(a), std::sin(a), 0.2 * std::sin(3.0 * a));
    }
    std::vector<RayHit> hits;
    map->target().ray_scene->intersect({origin}, directions, 0.0, 10.0, hits);
    std::size_t hit = 0;
    for (std::size_t k = 0; k < hits.size(); ++k) {
        if (!hits[k].hit()) continue;
        ++hit;
        const Eigen::Vector3d q = origin + hits[k].t * directions[k];
        CHECK(wallDistance(q) < 0.05);
        CHECK(hits[k].normal.dot(directions[k]) < 0.0);  // facing the sensor
    }
    CHECK(hit > 100u);  // the far corners are out of the window
    // Blocks (here one a chunk) beyond target_range leave the scene but stay in the map.
    const auto stats = map->statistics();
    std::map<std::string, double> s(stats.begin(), stats.end());
    CHECK(s.at("scene_chunks") < s.at("blocks"));
    CHECK(s.at("mesh_latency_scans") == 0.0);
    CHECK(s.at("blocks_remeshed") > 0.0);
    for (const char* name : {"integration_ms", "extraction_ms", "commit_ms"}) {
        CHECK(s.count(name) == 1);
    }
    const auto parts = map->memoryParts();
    std::size_t sum = 0;
    for (const auto& [name, bytes] : parts) sum += bytes;
    CHECK(sum == map->memoryBytes());
}

TEST_CASE("tsdf_blocks: its configuration is checked, naming the key", "[maps][tsdf_blocks]") {
    const std::vector<std::tuple<std::string, std::string, std::string>> bad{
        {"min_weight: 0\n", "min_weight", "> 0"},
        {"truncation: 0.5\n", "truncation", ">= 1 voxel"},
        {"voxel_size: -0.1\n", "voxel_size", "> 0"},
        {"target_range: -1\n", "target_range", ">= 0"},
        {"hit_normals: smooth\n", "hit_normals", "interpolated"},
        {"threads: -2\n", "threads", ">= 0"},
        {"min_cosine: 0\n", "min_cosine", "in (0, 1]"},
        {"fill_holes: 4\n", "fill_holes", "0 (off) to 3 samples"},
        {"scene_chunk: 3\n", "scene_chunk", "1, 2, 4, 8 or 16"},
        {"remesh_tolerance: -0.01\n", "remesh_tolerance", ">= 0"},
        {"weighting: cubic\n", "weighting", "linear"},
        {"truncaton: 3\n", "truncaton", "valid keys here"},
    };
    for (const auto& [line, key, what] : bad) {
        INFO(line);
        REQUIRE_THROWS_AS(makeMap("type: tsdf_blocks\n" + line), ConfigError);
        REQUIRE_THROWS_WITH(makeMap("type: tsdf_blocks\n" + line), Catch::Contains("map.yaml:2") &&
                                                                       Catch::Contains(key) &&
                                                                       Catch::Contains(what));
    }
}
