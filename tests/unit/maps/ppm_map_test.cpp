// map: {type: ppm} on the PPM paper's experiment (Cahier et al. 2011, Sec. 5, Fig. 3): a
// static ToF camera 1.3 m in front of a flat wall. The plane fit of the PPM's vertices gets
// better as frames accumulate and ends far below raw per-frame triangulation; vertices count
// their observations; the mesh is a ray-casting target.

#include <catch2/catch.hpp>

#include <numeric>

#include <Eigen/Eigenvalues>

#include "maps/ppm_map.hpp"
#include "sim/simulator.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

// RMS distance of the points to their least-squares plane.
double planeRms(const std::vector<Eigen::Vector3d>& points) {
    if (points.size() < 3) return 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    cov /= static_cast<double>(points.size());
    return std::sqrt(
        std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues()[0]));
}

sim::SimulationConfig wallConfig(int frames) {
    sim::SimulationConfig c;
    c.world = "wall";
    c.sensor = "tof";
    c.frames = frames;
    c.ground_truth.enabled = false;
    return c;
}

}  // namespace

TEST_CASE(
    "ppm map: on a static wall the plane fit improves with frames and beats raw triangulation",
    "[maps][ppm]") {
    const int frames = 40;
    const sim::Simulator simulator(wallConfig(frames));
    const SE3 pose = simulator.sensorPose(0.0);
    const auto map = mapRegistry().create(ConfigNode::parse("type: ppm\n"));
    auto& ppm = dynamic_cast<PpmMap&>(*map);
    std::vector<double> ppm_rms, raw_rms;
    for (int i = 0; i < frames; ++i) {
        const Scan scan = simulator.frame(static_cast<std::size_t>(i)).scan;
        REQUIRE(scan.isOrganised());
        map->integrate(scan, pose);
        ppm_rms.push_back(planeRms(ppm.ppm().mesh().vertices));
        PpmMesh raw{PpmMesh::Config{}};
        raw.integrate(scan, pose);
        raw_rms.push_back(planeRms(raw.mesh().vertices));
        if (i == 0) {
            // rho from the image: the SR4000's 0.25 deg pixels (the paper's 0.24).
            CHECK(ppm.ppm().lastFrame().rho_deg == Approx(0.25).margin(0.01));
            CHECK(ppm.ppm().lastFrame().new_triangles > 10000);
        }
    }
    WARN("plane-fit RMS [mm], PPM vs raw: frame 1 "
         << 1e3 * ppm_rms[0] << " / " << 1e3 * raw_rms[0] << ", frame 10 " << 1e3 * ppm_rms[9]
         << " / " << 1e3 * raw_rms[9] << ", frame " << frames << " " << 1e3 * ppm_rms.back()
         << " / " << 1e3 * raw_rms.back());
    // Frame 1 is the same triangulation.
    CHECK(ppm_rms[0] == Approx(raw_rms[0]));
    // From frame 10 on the PPM is better than raw, and it keeps improving. (Rays through the
    // holes of the first frames keep adding fresh, once-observed vertices, which is why the RMS
    // of all vertices falls more slowly than sigma / sqrt(n).)
    for (int i = 9; i < frames; ++i) CHECK(ppm_rms[i] < raw_rms[i]);
    for (int i = 10; i < frames; i += 10) CHECK(ppm_rms[i] < ppm_rms[i - 10]);
    CHECK(ppm_rms[frames - 1] < 0.9 * ppm_rms[9]);
    CHECK(ppm_rms[frames - 1] < 0.5 * raw_rms[frames - 1]);

    const TriangleMesh& mesh = ppm.ppm().mesh();
    mesh.validate("ppm mesh");
    const auto& gamma = mesh.vertex_attributes.at("observations");
    const double mean_gamma =
        std::accumulate(gamma.begin(), gamma.end(), 0.0) / static_cast<double>(gamma.size());
    CHECK(mean_gamma > 0.5 * frames);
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
