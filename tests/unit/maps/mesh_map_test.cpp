// map: {type: mesh}: its configuration refuses stages that do not fit; the target is empty
// until the first mesh and then a mesh with triangle normals; a drifting wall seen by two
// windows is one sheet in the global mesh; async re-meshing, once waited on, gives exactly the
// synchronous map's meshes; the same configuration twice gives the same mesh; the map says
// before which scan its target will be replaced, so the pipeline can let go of the old one.

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "maps/mesh_map.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

std::unique_ptr<Map> buildMap(const std::string& yaml) {
    return mapRegistry().create(ConfigNode::parse(yaml, "map.yaml"));
}

// Scans of the wall x = 0 (x = drift for the scans from `drift_from` on) from sensors
// walking along y, 4 m in front of it.
std::vector<Scan> walkAlongWall(int count, double drift, int drift_from) {
    std::vector<Scan> scans;
    for (int i = 0; i < count; ++i) {
        const double x = i >= drift_from ? drift : 0.0;
        scans.push_back(test::wallScan({-4.0, static_cast<double>(i), 1.5}, x, -10.0, 30.0, 3.0,
                                       6.0, 0.1, 0.005, static_cast<unsigned>(i + 1)));
    }
    return scans;
}

// Poisson on these small clouds is fastest with the pcl backend.
std::string wallMap(const std::string& merge = "nearest_view", int remesh_every = 3) {
    return "type: mesh\nwindow: 3\nremesh_every: " + std::to_string(remesh_every) +
           "\n"
           "mesher: {type: poisson, backend: pcl, density: support, depth: 7, threads: 1, "
           "max_distance: 0.15}\n"
           "pruner: {type: density_quantile, quantile: 0.1}\n"
           "fuser: {type: mesh_window, every: 3, merge: " +
           merge + "}\n";
}

}  // namespace

TEST_CASE("mesh map: a pruner reading an attribute the mesher does not provide is refused",
          "[maps][mesh]") {
    const std::string yaml =
        "type: mesh\nmesher: {type: poisson}\npruner: {type: density_quantile, attribute: "
        "observations}\n";
    REQUIRE_THROWS_AS(buildMap(yaml), ConfigError);
    REQUIRE_THROWS_WITH(buildMap(yaml), Catch::Contains("map.yaml:3") &&
                                            Catch::Contains("pruner 'density_quantile'") &&
                                            Catch::Contains("'observations'") &&
                                            Catch::Contains("mesher 'poisson' provides: density"));
    // The same check guards a map built in code.
    MeshMap::Config c;
    c.pruner = StageSpec<PrunerSlot>::of("{type: min_density, attribute: confidence}");
    REQUIRE_THROWS_AS(MeshMap(c), ConfigError);
    CHECK_NOTHROW(buildMap("type: mesh\npruner: {type: none}\n"));
}

TEST_CASE("mesh map: sub-stages are checked by their own registries", "[maps][mesh]") {
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nmesher: {type: poison}\n"),
                        Catch::Contains("map.yaml:2") &&
                            Catch::Contains("unknown mesher type 'poison'") &&
                            Catch::Contains("poisson"));
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nmesher: {type: poisson, depht: 9}\n"),
                        Catch::Contains("mesher.depht") && Catch::Contains("valid keys here"));
    // pcl::Poisson returns no octree densities.
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nmesher: {type: poisson, backend: pcl}\n"),
                        Catch::Contains("mesher.density") && Catch::Contains("support"));
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nwindow: 10\nfuser: {type: mesh_window, every: 30}\n"),
                        Catch::Contains("fuser") && Catch::Contains("every <= window"));
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nwindow: 10\nmin_scans: 11\nfuser: {type: none}\n"),
                        Catch::Contains("map.yaml:3") && Catch::Contains("in [1, window]"));
    // The resolved configuration spells out every sub-stage default.
    const YAML::Node resolved = mapRegistry().resolve(ConfigNode::parse("type: mesh\n"));
    CHECK(resolved["mesher"]["type"].as<std::string>() == "poisson");
    CHECK(resolved["mesher"]["depth"].as<int>() == 10);
    CHECK(resolved["pruner"]["quantile"].as<double>() == 0.1);
    CHECK(resolved["fuser"]["every"].as<int>() == 30);
    CHECK(resolved["window"].as<int>() == 30);
}

TEST_CASE("mesh map: the target is empty until the first mesh, then a mesh with normals",
          "[maps][mesh]") {
    const auto scans = walkAlongWall(3, 0.0, 3);
    const auto map = buildMap(
        "type: mesh\nwindow: 3\nremesh_every: 2\n"
        "mesher: {type: poisson, backend: pcl, density: support, depth: 6, max_distance: 0.15}\n"
        "fuser: {type: mesh_window, every: 3}\n");
    CHECK_FALSE(map->target().has(TargetKind::Mesh));
    map->integrate(scans[0], SE3::identity());
    CHECK_FALSE(map->target().has(TargetKind::Mesh));  // k = 2: not yet
    map->integrate(scans[1], SE3::identity());
    const RegistrationTarget t = map->target();
    REQUIRE(t.has(TargetKind::Mesh));
    CHECK(t.mesh->triangle_normals.size() == t.mesh->triangles.size());
    // The wall's normals face the sensors (-x), as the scans' normals do.
    CHECK(t.mesh->triangle_normals.front().x() < -0.9);
    // Memory: the window's scans, the local mesh and the (still empty) global mesh.
    const std::size_t bytes = map->memoryBytes();
    CHECK(bytes > t.mesh->memoryBytes());
    std::size_t sum = 0, local = 0;
    for (const auto& [part, b] : map->memoryParts()) {
        sum += b;
        if (part == "local_mesh") local = b;
    }
    CHECK(sum == bytes);
    // The mesh as PUMA counts it (Fig. 4): vertices x 3 x float64 + triangles x 3 x int32.
    CHECK(local == t.mesh->vertices.size() * 24 + t.mesh->triangles.size() * 12);
    map->integrate(scans[2], SE3::identity());
    CHECK(map->target().version > t.version);
    map->finish();
    REQUIRE(map->mesh());
    CHECK(map->mesh()->hasAttribute("density"));
    CHECK(map->mesh()->hasAttribute("view_distance"));

    Scan no_normals = scans[0];
    no_normals.normals.clear();
    CHECK_THROWS_AS(map->integrate(no_normals, SE3::identity()), DataError);
}

TEST_CASE("mesh map: max_target_age withholds a mesh whose window ended too long ago",
          "[maps][mesh]") {
    // Meshes after scans 2 and 4 (k = 2); with max_target_age 1 a mesh is a target for the
    // scan that made it and the next one only, which k = 2 never exceeds; with 0 it always is.
    const auto scans = walkAlongWall(5, 0.0, 5);
    // Whether the map offers a mesh target after each scan.
    const auto targets = [&](int remesh_every, int max_age) {
        const auto map =
            buildMap("type: mesh\nwindow: 3\nremesh_every: " + std::to_string(remesh_every) +
                     "\nmax_target_age: " + std::to_string(max_age) +
                     "\nmesher: {type: poisson, backend: pcl, density: support, "
                     "depth: 6, max_distance: 0.15}\nfuser: {type: none}\n");
        std::vector<bool> has;
        for (const auto& s : scans) {
            map->integrate(s, SE3::identity());
            has.push_back(map->target().has(TargetKind::Mesh));
        }
        return has;
    };
    CHECK(targets(2, 0) == std::vector<bool>{false, true, true, true, true});
    CHECK(targets(2, 1) == std::vector<bool>{false, true, true, true, true});
    // k = 3 with max_target_age 1: the scan after the next one finds no target.
    CHECK(targets(3, 1) == std::vector<bool>{false, false, true, true, false});
    REQUIRE_THROWS_WITH(buildMap("type: mesh\nmax_target_age: -1\n"),
                        Catch::Contains("max_target_age") && Catch::Contains(">= 0"));
}

TEST_CASE("mesh map: a drifting wall seen by two windows is one sheet in the global mesh",
          "[maps][mesh][fus]") {
    // Scans 0-2 see the wall at x = 0, scans 3-5 (the second window) at x = 3 cm.
    const auto scans = walkAlongWall(6, 0.03, 3);
    for (const std::string merge : {"nearest_view", "none"}) {
        INFO("merge " << merge);
        const auto map = buildMap(wallMap(merge));
        for (const auto& s : scans) map->integrate(s, SE3::identity());
        map->finish();
        const TriangleMesh global = *map->mesh();
        const EmbreeScene scene(global);
        int rays = 0, one = 0, two = 0;
        for (double y = -0.5; y <= 5.5; y += 0.07) {
            for (double z = 0.3; z <= 2.7; z += 0.2) {
                const int n = test::sheetsAlong(scene, {-0.5, y, z}, {1.0, 0.0, 0.0});
                ++rays;
                one += n == 1;
                two += n >= 2;
            }
        }
        WARN(merge << ": " << one << " of " << rays << " rays cross one sheet, " << two
                   << " two or more");
        if (merge == "none") {
            CHECK(two > 0.9 * rays);  // the reference: doubled
        } else {
            CHECK(two <= 0.01 * rays);
            CHECK(one >= 0.97 * rays);
        }
    }
}

TEST_CASE("mesh map: async re-meshing, waited on, gives the synchronous meshes", "[maps][mesh]") {
    const auto scans = walkAlongWall(7, 0.0, 7);
    std::vector<TriangleMesh> results, locals;
    for (const bool async : {false, true}) {
        std::string yaml = wallMap("nearest_view", 2);
        yaml += std::string("async: ") + (async ? "true" : "false") + "\n";
        const auto map = buildMap(yaml);
        for (const auto& s : scans) {
            map->integrate(s, SE3::identity());
            (void)map->target();  // never blocks; may be an older mesh when async
        }
        map->finish();
        results.push_back(*map->mesh());
        locals.push_back(*map->target().mesh);
    }
    for (const auto* pair : {&results, &locals}) {
        const TriangleMesh& sync = (*pair)[0];
        const TriangleMesh& async = (*pair)[1];
        REQUIRE(sync.triangles.size() > 1000);
        REQUIRE(sync.vertices.size() == async.vertices.size());
        REQUIRE(sync.triangles.size() == async.triangles.size());
        CHECK(sync.vertices == async.vertices);
        CHECK(sync.triangles == async.triangles);
    }
}

TEST_CASE("mesh map: it says which integrate() will replace its target, never when async",
          "[maps][mesh]") {
    // remesh_every 2 and fusion every 3: re-meshes after scans 2, 3, 5, 6, 8 and 9 (1-based).
    const auto scans = walkAlongWall(9, 0.0, 9);
    for (const bool async : {false, true}) {
        INFO("async " << async);
        std::string yaml = wallMap("nearest_view", 2);
        yaml += std::string("async: ") + (async ? "true" : "false") + "\n";
        const auto map = buildMap(yaml);
        std::vector<int> predicted, replaced;
        for (std::size_t i = 0; i < scans.size(); ++i) {
            const bool says = map->replacesTargetOnIntegrate();
            const std::uint64_t before = map->target().version;
            map->integrate(scans[i], SE3::identity());
            if (says) predicted.push_back(static_cast<int>(i) + 1);
            if (!async && map->target().version != before)
                replaced.push_back(static_cast<int>(i) + 1);
        }
        map->finish();
        if (async) {
            CHECK(predicted.empty());  // the target may change at any time: nothing to promise
        } else {
            CHECK(predicted == std::vector<int>{2, 3, 5, 6, 8, 9});
            CHECK(replaced == predicted);
        }
    }
}

TEST_CASE("mesh map: the same configuration twice gives the same mesh", "[maps][mesh]") {
    // The whole pipeline with its own poses (frame-to-frame bootstrap, then ray casting onto
    // the mesh) on 6 simulated city sweeps: the odometry's parallel sums, Poisson (one thread)
    // and the fuser are deterministic, so the global meshes are identical.
    // Both backends: configs/puma.yaml's (pcl on 10 cm voxels, support density) and Open3D's.
    const std::string mesher = GENERATE(
        as<std::string>{},
        "voxel: 0.1\n  mesher: {type: poisson, backend: pcl, density: support, depth: 7, "
        "threads: 1, max_distance: 1.0}",
        "mesher: {type: poisson, backend: open3d, depth: 7, threads: 1, max_distance: 1.0}");
    INFO(mesher);
    const test::SimScans s = test::cityScans(6, 1, 0, 15.0);
    const std::string yaml = R"(
normals: {type: range_image}
registration:
  association: {type: ray_cast, max_distance: 1.0}
bootstrap: {scans: 3, association: {type: point_map}}
map:
  type: mesh
  window: 3
  min_scans: 3
  remesh_every: 3
  )" + mesher + R"(
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 3}
)";
    std::vector<TriangleMesh> meshes;
    for (int run = 0; run < 2; ++run) {
        OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "twice.yaml")));
        for (const Scan& scan : s.scans) {
            Scan raw = scan;
            raw.normals.clear();
            (void)pipeline.processFrame(raw);
        }
        pipeline.map().finish();
        REQUIRE(pipeline.map().mesh());
        meshes.push_back(*pipeline.map().mesh());
    }
    REQUIRE(meshes[0].triangles.size() > 5000);
    CHECK(meshes[0].vertices.size() == meshes[1].vertices.size());
    CHECK(meshes[0].triangles.size() == meshes[1].triangles.size());
    CHECK(meshes[0].vertices == meshes[1].vertices);
    CHECK(meshes[0].triangles == meshes[1].triangles);
}
