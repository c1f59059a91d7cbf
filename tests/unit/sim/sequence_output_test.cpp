// simulateSequence writes the KITTI layout: the KITTI reader gets back the poses and scans,
// the same seed gives the same bytes, and simulation.yaml reproduces the configuration.

#include <filesystem>
#include <map>

#include <catch2/catch.hpp>

#include "core/config_node.hpp"
#include "core/error.hpp"
#include "io/kitti_sequence.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "sim/simulate_sequence.hpp"
#include "sim/simulator.hpp"
#include "support/test_data.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;
using lidarmesh::test::readTree;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {

// A short city drive with everything switched on: moving cars, motion distortion, a dense pass.
SimulationConfig everythingOn() {
    SimulationConfig c = sim_test::quickCity(2);
    c.city.moving_cars = 6;
    c.lidar.motion_distortion = true;
    c.ground_truth.dense_every = 1;
    c.ground_truth.spacing = 0.3;
    return c;
}

// everythingOn() simulated once for all the tests of this file.
const fs::path& everythingOnOutput() {
    static const fs::path dir = [] {
        const fs::path d = scratchDir("sim_everything");
        simulateSequence(everythingOn(), d.string());
        return d;
    }();
    return dir;
}

}  // namespace

TEST_CASE("the same seed gives byte-identical output, another seed other scans", "[sim][output]") {
    const auto again = scratchDir("sim_same_seed");
    simulateSequence(everythingOn(), again.string());
    const auto files = readTree(everythingOnOutput()), files_again = readTree(again);
    REQUIRE(files.size() >= 10);  // 2 scans, 2 time stamps, poses, calib, times, 2 plys, yaml
    CHECK(files.count("sequences/00/timestamps/000001.bin") == 1);
    for (const auto& [name, bytes] : files) {
        INFO(name);
        REQUIRE(files_again.count(name) == 1);
        CHECK(files_again.at(name) == bytes);
    }

    // The seed drives the noise (and the worlds, see worlds_test.cpp).
    SimulationConfig one = sim_test::quickConfig("wall", "tof", 2), two = one;
    two.seed = 2;
    CHECK(Simulator(one).frame(1).scan.points != Simulator(two).frame(1).scan.points);
}

TEST_CASE("the KITTI reader reads the simulated sequence back", "[sim][output]") {
    const SimulationConfig c = everythingOn();
    const fs::path& dir = everythingOnOutput();

    const KittiSequence sequence(dir.string(), "00");
    REQUIRE(sequence.size() == 2);
    REQUIRE(sequence.groundTruth());
    const Trajectory& gt = *sequence.groundTruth();
    REQUIRE(gt.size() == 2);

    const Simulator sim(c);
    const SE3 origin = sim.sensorPose(0.0).inverse();
    CHECK((gt.poses[0].matrix() - Eigen::Matrix4d::Identity()).norm() < 1e-12);
    for (std::size_t i = 0; i < 2; ++i) {
        const SE3 expected = origin * sim.sensorPose(sim.frameTime(i));
        CHECK((gt.poses[i].matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-6);

        const Frame frame = sequence.read(i);
        const Measurement m = sim.frame(i);
        REQUIRE(frame.scan.size() == m.scan.size());
        REQUIRE(frame.scan.hasTimes());
        double worst = 0.0, worst_time = 0.0;
        for (std::size_t k = 0; k < m.scan.size(); ++k) {
            worst = std::max(worst, (frame.scan.points[k] - m.scan.points[k]).norm());
            worst_time = std::max(worst_time, std::abs(frame.scan.times[k] - m.scan.times[k]));
        }
        CHECK(worst < 1e-4);  // float32 on disk
        CHECK(worst_time < 1e-7);
    }

    // world.ply and ground_truth.ply are in the frame of the first pose, like the poses.
    const TriangleMesh world = readPly((dir / "world.ply").string());
    CHECK(world.triangles.size() == sim.world().static_mesh.triangles.size());
    const auto gt_points = readPointCloud((dir / "ground_truth.ply").string());
    REQUIRE(gt_points.size() > 10000);
    const sim_test::MeshDistance distance(world, 2.0);
    for (std::size_t k = 0; k < gt_points.size(); k += 25) REQUIRE(distance(gt_points[k]) < 1e-3);

    // simulation.yaml gives back the configuration.
    const SimulationConfig back =
        readSimulationConfig(ConfigNode::load((dir / "simulation.yaml").string()));
    CHECK(back == c);
}

TEST_CASE("a ToF sequence keeps its pixel grid on disk", "[sim][output]") {
    SimulationConfig c = sim_test::quickConfig("wall", "tof", 2);
    const auto dir = scratchDir("sim_tof");
    simulateSequence(c, dir.string());
    const KittiSequence sequence(dir.string(), "00");
    REQUIRE(sequence.size() == 2);
    const Frame frame = sequence.read(1);
    REQUIRE(frame.scan.isOrganised());
    CHECK(frame.scan.width == 176);
    CHECK(frame.scan.height == 144);
    CHECK(frame.scan.pixels == Simulator(c).frame(1).scan.pixels);
}

TEST_CASE("a second simulation into the same folder replaces the first", "[sim][output]") {
    const auto dir = scratchDir("sim_replace");
    simulateSequence(sim_test::quickConfig("wall", "tof", 4), dir.string());
    simulateSequence(sim_test::quickConfig("wall", "tof", 2), dir.string());
    CHECK(KittiSequence(dir.string(), "00").size() == 2);

    // A KITTI sequence that the simulator did not write is never overwritten.
    const auto foreign = scratchDir("sim_foreign");
    fs::create_directories(foreign / "sequences" / "00" / "velodyne");
    CHECK_THROWS_AS(simulateSequence(sim_test::quickConfig("wall", "tof", 1), foreign.string()),
                    DataError);
}
