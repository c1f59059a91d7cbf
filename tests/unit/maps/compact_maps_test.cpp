// Maps whose memory follows the sensor rather than the drive: the mesh map's final global
// mesh tiles and tsdf_blocks' evicted blocks. Spilling tiles to disk gives the same mesh.ply
// byte for byte; evicting blocks gives the same triangles as keeping them all; the decimated
// tiles stay within their bound.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <set>

#include "fusion/mesh_decimation.hpp"
#include "maps/detail/mesh_tiles.hpp"
#include "maps/map.hpp"
#include "sim/simulator.hpp"
#include "support/test_data.hpp"
#include "unit/meshing/mesh_test_support.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;

namespace {

std::unique_ptr<Map> makeMap(const std::string& yaml) {
    return mapRegistry().create(ConfigNode::parse(yaml, "map.yaml"));
}

std::string bytesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::multiset<std::array<double, 9>> triangleSet(const TriangleMesh& m) {
    std::multiset<std::array<double, 9>> out;
    for (const auto& t : m.triangles) {
        std::array<std::array<double, 3>, 3> c;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d v = maps_detail::MeshTiles::snapped(m.vertices[t[k]]);
            c[k] = {v.x(), v.y(), v.z()};
        }
        std::sort(c.begin(), c.end());
        out.insert(
            {c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    return out;
}

// A sensor walking 40 m along a wall, 4 m in front of it.
std::vector<Scan> wallWalk() {
    std::vector<Scan> scans;
    for (int i = 0; i < 40; ++i) {
        scans.push_back(test::wallScan({-4.0, static_cast<double>(i), 1.5}, 0.0, -8.0, 48.0, 3.0,
                                       8.0, 0.1, 0.005, static_cast<unsigned>(i + 1)));
    }
    return scans;
}

std::string wallMeshMap(const std::string& global_mesh) {
    return "type: mesh\nwindow: 4\nremesh_every: 4\n"
           "mesher: {type: poisson, backend: pcl, density: support, depth: 7, threads: 1, "
           "max_distance: 0.15}\n"
           "pruner: {type: density_quantile, quantile: 0.1}\n"
           "fuser: {type: mesh_window, every: 4}\n"
           "global_mesh: " +
           global_mesh + "\n";
}

}  // namespace

TEST_CASE("mesh map: final tiles spilled to disk give the same mesh.ply, and less memory",
          "[maps][mesh][tiles]") {
    const auto dir = test::scratchDir("compact_mesh_map");
    const auto scans = wallWalk();
    std::vector<std::size_t> global_memory;
    for (const bool spill : {false, true}) {
        const auto map = makeMap(wallMeshMap(
            "{tile: 4, final_distance: 10, spill: " + std::string(spill ? "true" : "false") + "}"));
        const auto out = dir / (spill ? "spilled" : "in_memory");
        std::filesystem::create_directories(out);
        map->setTileFolder((out / "mesh_tiles").string());
        std::size_t before_finish = 0;
        for (const auto& s : scans) map->integrate(s, SE3::identity());
        for (const auto& [name, bytes] : map->memoryParts()) {
            if (name == "global_mesh") before_finish = bytes;
        }
        global_memory.push_back(before_finish);
        map->finish();
        REQUIRE(map->writeMesh((out / "mesh.ply").string()));
        CHECK(std::filesystem::exists(out / "mesh_tiles" / "index.csv") == spill);
    }
    CHECK(bytesOf(dir / "spilled" / "mesh.ply") == bytesOf(dir / "in_memory" / "mesh.ply"));
    // 30 of 40 m behind the sensor: final tiles, held encoded in memory or spilled.
    CHECK(global_memory[1] < global_memory[0]);
}

TEST_CASE("mesh map: decimated final tiles stay within max_error of the exact mesh",
          "[maps][mesh][tiles]") {
    const auto scans = wallWalk();
    std::vector<TriangleMesh> meshes;
    for (const std::string max_error : {"0", "0.02"}) {
        const auto map =
            makeMap(wallMeshMap("{tile: 4, final_distance: 10, max_error: " + max_error + "}"));
        for (const auto& s : scans) map->integrate(s, SE3::identity());
        map->finish();
        meshes.push_back(*map->mesh());
    }
    INFO(meshes[0].triangles.size()
         << " triangles exact, " << meshes[1].triangles.size() << " decimated");
    CHECK(meshes[1].triangles.size() < meshes[0].triangles.size() * 3 / 4);
    CHECK(sampledDistance(meshes[1], meshes[0], 1.0) <= 0.02);
    CHECK(sampledDistance(meshes[0], meshes[1], 1.0) <= 0.02);
}

TEST_CASE("tsdf_blocks: evicted blocks give the triangles of a map that keeps them all",
          "[maps][tsdf_blocks][tiles]") {
    const auto dir = test::scratchDir("compact_tsdf_blocks");
    sim::SimulationConfig c = sim_test::quickCity(30);
    c.ground_truth.enabled = false;
    c.lidar.azimuth_steps = 500;  // a quarter of the rays: the test is about blocks, not detail
    const sim::Simulator sim(c);
    const std::string base =
        "type: tsdf_blocks\nvoxel_size: 0.2\nintegration_voxel: 0.2\nmax_range: 10\n"
        "target_range: 10\nscene_chunk: 1\nthreads: 1\n";
    const auto keep = makeMap(base);
    const auto evict = makeMap(base +
                               "evict_distance: 17\nglobal_mesh: {tile: 4, "
                               "final_distance: 21}\n");
    const auto evict_memory = makeMap(base +
                                      "evict_distance: 17\nglobal_mesh: {tile: 4, "
                                      "final_distance: 21, spill: false}\n");
    std::filesystem::create_directories(dir / "spilled");
    std::filesystem::create_directories(dir / "in_memory");
    evict->setTileFolder((dir / "spilled" / "mesh_tiles").string());
    evict_memory->setTileFolder((dir / "in_memory" / "mesh_tiles").string());
    sim::Measurement m;
    std::size_t tsdf_keep = 0, tsdf_evict = 0;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        sim.frame(i, m);
        const SE3 pose = sim.sensorPose(sim.frameTime(i));
        for (Map* map : {keep.get(), evict.get(), evict_memory.get()}) map->integrate(m.scan, pose);
    }
    for (const auto& [name, bytes] : keep->memoryParts()) {
        if (name == "tsdf_grid") tsdf_keep = bytes;
    }
    for (const auto& [name, bytes] : evict->memoryParts()) {
        if (name == "tsdf_grid") tsdf_evict = bytes;
    }
    INFO("TSDF " << tsdf_keep << " bytes kept, " << tsdf_evict << " with eviction");
    CHECK(tsdf_evict < 0.8 * static_cast<double>(tsdf_keep));
    for (Map* map : {keep.get(), evict.get(), evict_memory.get()}) map->finish();
    // Marching cubes makes a few zero-area triangles (a vertex on a sample is on several
    // edges); welding by position drops them: the tiles hold every other triangle.
    const TriangleMesh all = *keep->mesh(), tiled = *evict->mesh();
    const auto a = triangleSet(all), b = triangleSet(tiled);
    std::vector<std::array<double, 9>> only_all, only_tiled;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(only_all));
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(only_tiled));
    INFO(a.size() << " triangles kept, " << b.size() << " evicted; " << only_all.size()
                  << " only in the first, " << only_tiled.size() << " only in the second");
    CHECK((only_all.empty() && only_tiled.empty()));
    REQUIRE(evict->writeMesh((dir / "spilled" / "mesh.ply").string()));
    REQUIRE(evict_memory->writeMesh((dir / "in_memory" / "mesh.ply").string()));
    CHECK(bytesOf(dir / "spilled" / "mesh.ply") == bytesOf(dir / "in_memory" / "mesh.ply"));
    CHECK(std::filesystem::exists(dir / "spilled" / "mesh_tiles" / "index.csv"));
}
