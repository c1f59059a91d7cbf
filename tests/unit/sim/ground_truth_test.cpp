// The ground-truth cloud: on the mesh, uniform, and only where the sensor could see.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "io/point_cloud_io.hpp"
#include "sim/frame_scene.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/observed_surface.hpp"
#include "sim/simulate_sequence.hpp"
#include "sim/simulator.hpp"
#include "sim/spinning_lidar.hpp"
#include "sim/tof_camera.hpp"
#include "support/test_data.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

TEST_CASE("every ground-truth point of a city drive lies on the world mesh", "[sim][gt]") {
    SimulationConfig c = sim_test::quickCity(3);
    c.ground_truth.spacing = 0.2;
    c.ground_truth.dense_every = 2;
    const Simulator sim(c);
    ObservedSurface observed(c.ground_truth.cell);
    Measurement m;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        sim.frame(i, m);
        observed.add(m.observed, static_cast<int>(i));
        if (i % 2 == 0) {
            sim.densePass(i, m);
            observed.add(m.observed, static_cast<int>(i));
        }
    }
    const TriangleMesh& mesh = sim.world().static_mesh;
    const GroundTruthCloud cloud = observed.sample(mesh, sim.staticScene(), 0.2, 120.0);
    REQUIRE(cloud.points.size() > 20000);
    REQUIRE(cloud.normals.size() == cloud.points.size());

    // An independent check: the distance to the nearest triangle of the mesh.
    const sim_test::MeshDistance distance(mesh, 2.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < cloud.points.size(); i += 7) {
        worst = std::max(worst, distance(cloud.points[i]));
    }
    CHECK(worst < 1e-3);
    // And each point on the triangle it names, with that triangle's normal.
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        const auto& t = mesh.triangles[cloud.triangles[i]];
        const Eigen::Vector3d q = sim_test::closestOnTriangle(
            cloud.points[i], mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        REQUIRE((q - cloud.points[i]).norm() < 1e-9);
    }
}

TEST_CASE("surfaces hidden from the sensor stay out of the ground truth", "[sim][gt]") {
    // A 2 m cube on the ground, 6 m in front of a LiDAR 1.73 m up: the ground under it and its
    // far side are never seen, its top and front are.
    TriangleMesh mesh = sim_test::quadMesh({-20, -20, 0}, {20, -20, 0}, {20, 20, 0}, {-20, 20, 0});
    MeshBuilder(mesh).addBox({7.0, 0.0, 0.0}, {2.0, 2.0, 1.2}, 0.0);
    const EmbreeScene scene(mesh);
    LidarConfig lc;
    lc.range_noise = 0.0;
    const auto dense = SpinningLidar(SpinningLidar::hdl64Elevations(), lc).densePass(2);
    const SE3 pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 1.73));
    Rng rng(1);
    Measurement m;
    dense->measure(
        FrameScene(scene), [&](double) { return pose; }, 0.0, rng, m);
    ObservedSurface observed(0.5);
    observed.add(m.observed, 0);
    const GroundTruthCloud cloud = observed.sample(mesh, scene, 0.1, 120.0);
    std::size_t top = 0, front = 0;
    for (const auto& p : cloud.points) {
        if (std::abs(p.z()) < 1e-9) {  // on the ground, but not under the cube
            REQUIRE_FALSE((p.x() > 6.0 && p.x() < 8.0 && std::abs(p.y()) < 1.0));
            continue;
        }
        // On the cube: only its front and its top face the sensor.
        const bool on_front = std::abs(p.x() - 6.0) < 1e-9, on_top = std::abs(p.z() - 1.2) < 1e-9;
        REQUIRE((on_front || on_top));
        top += on_top;
        front += on_front;
    }
    // The lattice gives 100 points per square metre of observed surface.
    CHECK(front == Approx(2.0 * 1.2 * 100).epsilon(0.05));
    CHECK(top > 25u);
}

TEST_CASE("ground-truth points are spread uniformly at the configured spacing", "[sim][gt]") {
    // A ToF camera fully seeing a wall: the points per square metre in the middle of the view.
    const EmbreeScene scene(sim_test::wallAt(1.3, 5.0));
    TriangleMesh mesh = sim_test::wallAt(1.3, 5.0);
    TofConfig tc;
    Rng rng(1);
    Measurement m;
    TofCamera(tc).measure(
        FrameScene(scene), [](double) { return SE3::identity(); }, 0.0, rng, m);
    ObservedSurface observed(0.05);
    observed.add(m.observed, 0);
    const double spacing = 0.01;
    const GroundTruthCloud cloud = observed.sample(mesh, scene, spacing, 10.0);
    std::size_t inside = 0;
    for (const auto& p : cloud.points) inside += std::abs(p.y()) < 0.2 && std::abs(p.z()) < 0.2;
    CHECK(double(inside) == Approx(0.4 * 0.4 / (spacing * spacing)).epsilon(0.02));
}

TEST_CASE("ground_truth.max_range keeps only surface seen from within that range",
          "[sim][gt]") {
    SimulationConfig c = sim_test::quickCity(3);
    c.ground_truth.spacing = 0.2;
    const auto full_dir = test::scratchDir("gt_range_full");
    const auto near_dir = test::scratchDir("gt_range_30");
    simulateSequence(c, full_dir.string());
    c.ground_truth.max_range = 30.0;
    simulateSequence(c, near_dir.string());

    const auto full = readPointCloud((full_dir / "ground_truth.ply").string());
    const auto near = readPointCloud((near_dir / "ground_truth.ply").string());
    const Simulator sim(c);
    // The written cloud is in the first frame's sensor frame, as the poses are.
    const SE3 first = sim.sensorPose(0.0);
    auto nearestPose = [&](const Eigen::Vector3d& p) {
        double best = 1e300;
        for (std::size_t i = 0; i < sim.numFrames(); ++i) {
            const Eigen::Vector3d sensor = sim.sensorPose(sim.frameTime(i)).translation();
            best = std::min(best, (sensor - first * p).norm());
        }
        return best;
    };
    REQUIRE(!near.empty());
    CHECK(near.size() < full.size());
    double farthest = 0.0;
    for (const auto& p : near) farthest = std::max(farthest, nearestPose(p));
    CHECK(farthest <= 30.0 + 1e-6);
    // The full cloud does reach beyond 30 m, so the crop removed something real.
    std::size_t beyond = 0;
    for (const auto& p : full) beyond += nearestPose(p) > 30.0 ? 1 : 0;
    CHECK(beyond > 0);
}
