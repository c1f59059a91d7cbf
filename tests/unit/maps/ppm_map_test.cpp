// map: {type: ppm} on the PPM paper's experiment (Cahier et al. 2011, Sec. 5, Fig. 3): a
// static ToF camera 1.3 m in front of a flat wall, 200 frames. The plane fit of the PPM's
// vertices (the map's per-frame statistics, which `lidarmesh run` writes to map_stats.csv)
// beats raw per-frame triangulation from frame 10 on and gets better as frames accumulate;
// vertices count their observations; the mesh is a ray-casting target; `lidarmesh run` writes
// the curve (map_stats.csv), the memory parts and every K-th local mesh.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "maps/ppm_map.hpp"
#include "sim/simulator.hpp"
#include "sim/wall_experiment.hpp"
#include "support/test_data.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

double statistic(const std::vector<std::pair<std::string, double>>& stats,
                 const std::string& name) {
    for (const auto& [n, v] : stats) {
        if (n == name) return v;
    }
    FAIL("no statistic " << name);
    return 0.0;
}

}  // namespace

TEST_CASE("ppm map: on a static wall the plane fit improves with frames and beats raw triangulation",
          "[maps][ppm]") {
    const int frames = 200;
    const sim::Simulator simulator(sim::wallExperiment(frames));
    const SE3 pose = simulator.sensorPose(0.0);
    const auto map = mapRegistry().create(ConfigNode::parse("type: ppm\n"));
    auto& ppm = dynamic_cast<PpmMap&>(*map);
    std::vector<double> rms, raw_rms, r, raw_r;
    std::size_t first_vertices = 0;
    sim::Measurement m;
    for (int i = 0; i < frames; ++i) {
        simulator.frame(static_cast<std::size_t>(i), m);
        REQUIRE(m.scan.isOrganised());
        map->integrate(m.scan, pose);
        const auto stats = map->statistics();
        rms.push_back(statistic(stats, "plane_rms_m"));
        raw_rms.push_back(statistic(stats, "raw_plane_rms_m"));
        r.push_back(statistic(stats, "plane_correlation"));
        raw_r.push_back(statistic(stats, "raw_plane_correlation"));
        if (i == 0) {
            // rho from the image: the SR4000's 0.25 deg pixels (the paper's 0.24).
            CHECK(ppm.ppm().lastFrame().rho_deg == Approx(0.25).margin(0.01));
            CHECK(ppm.ppm().lastFrame().new_triangles > 10000);
            first_vertices = ppm.ppm().mesh().vertices.size();
            // Frame 1 is the raw triangulation.
            CHECK(rms[0] == Approx(raw_rms[0]));
            CHECK(r[0] == Approx(raw_r[0]));
        }
    }
    auto at = [&](int frame) {
        const auto i = static_cast<std::size_t>(frame - 1);
        return "frame " + std::to_string(frame) + ": rms " + std::to_string(1e3 * rms[i]) +
               " / " + std::to_string(1e3 * raw_rms[i]) + " mm, r " + std::to_string(r[i]) +
               " / " + std::to_string(raw_r[i]);
    };
    WARN("plane fit, PPM / raw: " << at(1) << "; " << at(10) << "; " << at(50) << "; " << at(200));
    // From frame 10 on the PPM fits the plane better than raw data, by both measures.
    for (int i = 9; i < frames; ++i) {
        CHECK(rms[i] < raw_rms[i]);
        CHECK(r[i] > raw_r[i]);
    }
    // The RMS falls as frames accumulate. (Rays through the holes of the first frames keep
    // adding fresh, once-observed vertices, which is why the RMS of all vertices falls more
    // slowly than sigma / sqrt(n).)
    for (const int frame : {25, 50, 100, 200}) CHECK(rms[frame - 1] < rms[frame / 2 - 1]);
    CHECK(rms[frames - 1] < 0.5 * raw_rms[frames - 1]);

    const TriangleMesh& mesh = ppm.ppm().mesh();
    mesh.validate("ppm mesh");
    // The vertices of the first frame have been observed in every frame since: Gamma grows by
    // the angular gain, about 1 a frame from the pixel whose ray passes through the vertex
    // (half of that at the image border, where the pixel has fewer neighbours).
    const auto& gamma = mesh.vertex_attributes.at("observations");
    const std::vector<double> first(gamma.begin(),
                                    gamma.begin() + static_cast<std::ptrdiff_t>(first_vertices));
    WARN("observation count Gamma of the first frame's vertices: median "
         << test::quantile(first, 0.5) << ", 10 % quantile " << test::quantile(first, 0.1));
    CHECK(test::quantile(first, 0.5) > 0.9 * frames);
    CHECK(test::quantile(first, 0.1) > 0.4 * frames);
    // The target is the mesh, with normals facing the camera (-x of the wall's frame).
    const RegistrationTarget t = map->target();
    REQUIRE(t.has(TargetKind::Mesh));
    CHECK(t.mesh->triangles.size() == mesh.triangles.size());
    CHECK(map->mesh()->hasAttribute("observations"));
}

TEST_CASE("ppm map: an unorganised sweep is triangulated through its spherical range image",
          "[maps][ppm]") {
    const test::SimScans s = test::cityScans(2, 1, 0, 30.0);
    PpmMesh::Config c;
    c.continuity = 0.1;
    PpmMesh ppm(c);
    ppm.integrate(s.scans[0], s.poses[0]);
    const std::size_t first = ppm.mesh().triangles.size();
    REQUIRE(first > 20000);
    // The triangles lie on the world's surfaces.
    const auto samples = test::sampleSurface(ppm.mesh(), 0.2);
    const auto d = test::distancesToMesh(samples, s.world, 0.5);
    CHECK(test::fractionBelow(d, 0.1) > 0.9);
    // The next sweep, 0.1 s later, mostly observes the mesh it made.
    ppm.integrate(s.scans[1], s.poses[1]);
    const auto& f = ppm.lastFrame();
    CHECK(f.observed > f.pixels / 2);
    CHECK(ppm.mesh().triangles.size() < 1.5 * first);
}

TEST_CASE("ppm map: lidarmesh run writes the plane-fit curve and the local meshes",
          "[maps][ppm][cli]") {
    namespace fs = std::filesystem;
    const fs::path dir = test::scratchDir("ppm_run");
    std::string out;
    REQUIRE(test::runCli("simulate --world wall --sensor tof --frames 8 --no-ground-truth --out " +
                             (dir / "data").string(),
                         &out) == 0);
    std::ofstream(dir / "ppm.yaml") << "preprocess: {min_range: 0.1, max_range: 5.0}\n"
                                       "normals: {type: pca}\n"
                                       "registration: {association: {type: ray_cast}}\n"
                                       "bootstrap: {scans: 1}\n"
                                       "map: {type: ppm}\n";
    const fs::path res = dir / "res";
    REQUIRE(test::runCli("run --config " + (dir / "ppm.yaml").string() + " --data " +
                             (dir / "data").string() + " --sequence 00 --out " + res.string() +
                             " --save-local-meshes=3",
                         &out) == 0);
    INFO(out);
    auto lines = [](const fs::path& p) {
        std::ifstream in(p);
        std::vector<std::string> all;
        for (std::string line; std::getline(in, line);) all.push_back(line);
        return all;
    };
    // One row a frame: the PPM's plane fit and the raw triangulation's (the paper's Fig. 3).
    const auto stats = lines(res / "map_stats.csv");
    REQUIRE(stats.size() == 9);
    CHECK_THAT(stats[0], Catch::StartsWith("frame,vertices,triangles") &&
                             Catch::Contains("plane_correlation") &&
                             Catch::Contains("raw_plane_rms_m"));
    // Memory by part: the mesh as PUMA counts it, its attributes, the target.
    const auto memory = lines(res / "memory.csv");
    REQUIRE(memory.size() == 9);
    CHECK(memory[0] == "frame,map_bytes,mesh,mesh_attributes,target,process_rss");
    // Every 3rd local mesh (the PPM offers a new one each frame): frames 0, 3, 6.
    for (const char* f : {"local_mesh_000000.ply", "local_mesh_000003.ply", "local_mesh_000006.ply"})
        CHECK(fs::exists(res / "local_meshes" / f));
    CHECK(std::distance(fs::directory_iterator(res / "local_meshes"), fs::directory_iterator{}) == 3);
    CHECK(fs::exists(res / "mesh.ply"));
}
