// The vehicle's trajectory: continuous, realistic in speed and attitude, long enough for the
// KITTI segments, on the road and never through geometry.

#include <cmath>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "sim/frame_scene.hpp"
#include "sim/simulator.hpp"
#include "sim/units.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

// Checks `frames` frames of the vehicle in `world`: pose jumps, attitude, height above the
// road, and that the straight segment between consecutive sensor positions hits nothing,
// neither the static world nor a moving car.
void checkDrive(const std::string& world, int frames) {
    SimulationConfig config = sim_test::quickConfig(world, "hdl64", frames);
    if (world == "city") config.city.moving_cars = 20;
    const Simulator sim(config);
    const double dt = sim.sensor().period();
    const double max_step = config.trajectory.max_speed * dt + 1e-6;
    std::vector<Eigen::Vector3d> origins, segments, down;
    for (int i = 0; i < frames; ++i) {
        const double t = sim.frameTime(i);
        const SE3 pose = sim.sensorPose(t);
        const SE3 next = sim.sensorPose(t + dt);
        REQUIRE((next.translation() - pose.translation()).norm() <= max_step);
        REQUIRE((pose.inverse() * next).angle() < deg2rad(5.0));
        // Small pitch and roll: the sensor's z axis stays within 5 deg of the vertical.
        REQUIRE(pose.rotation().col(2).z() > std::cos(deg2rad(5.0)));
        origins.push_back(pose.translation());
        segments.push_back(next.translation() - pose.translation());
        down.push_back(-Eigen::Vector3d::UnitZ());
        if (!sim.world().moving.empty()) {
            RayBatch ray;
            ray.origins = {pose.translation()};
            ray.directions = {segments.back()};
            FrameScene(sim.staticScene(), sim.world(), t).intersect(ray, 0.0, 1.0);
            REQUIRE_FALSE(ray.hits[0].hit());
        }
    }
    std::vector<RayHit> hits;
    sim.staticScene().intersect(origins, segments, 0.0, 1.0, hits);
    for (const RayHit& h : hits) REQUIRE_FALSE(h.hit());
    sim.staticScene().intersect(origins, down, 0.0, 10.0, hits);
    for (const RayHit& h : hits) {
        REQUIRE(h.hit());
        REQUIRE(h.t == Approx(config.trajectory.sensor_height).margin(0.02));
    }
}

}  // namespace

TEST_CASE("the city drive is continuous, on the road and never through geometry",
          "[sim][trajectory]") {
    checkDrive("city", 300);
}

TEST_CASE("the rural drive is continuous, on the road and never through geometry",
          "[sim][trajectory]") {
    checkDrive("rural", 300);
}

TEST_CASE("the city loop is long enough for every KITTI segment", "[sim][trajectory]") {
    const World world = buildCityWorld(CityConfig{}, 1);
    REQUIRE(world.route);
    CHECK(world.route->closed());
    CHECK(world.route->length() >= 1000.0);
    // 1,100 frames at 10 Hz drive past 800 m, the longest KITTI segment, without a jump.
    const TrajectoryConfig tc;
    const VehicleTrajectory drive(world.route, world.route_start, tc, 110.0, 7);
    CHECK(drive.distanceAt(110.0) > 800.0);
    double top = 0.0;
    for (double t = 0.0; t < 110.0; t += 0.05) {
        top = std::max(top, drive.speedAt(t));
        REQUIRE(drive.speedAt(t) <= tc.max_speed + 1e-9);
        // Braking and accelerating within bounds: the speed changes by at most a * 0.05 s.
        REQUIRE(std::abs(drive.speedAt(t + 0.05) - drive.speedAt(t)) <=
                0.05 * tc.deceleration + 1e-6);
    }
    CHECK(top > 0.7 * tc.max_speed);
}

TEST_CASE("an open road too short for the frames is a configuration error", "[sim][trajectory]") {
    SimulationConfig c = sim_test::quickConfig("rural", "hdl64", 5000);
    c.rural.length = 500.0;
    CHECK_THROWS_AS(Simulator(c), ConfigError);
}

TEST_CASE("the wall's sensor stands still", "[sim][trajectory]") {
    const Simulator sim(sim_test::quickConfig("wall", "tof", 3));
    CHECK(sim.sensorPose(0.0).translation().norm() == 0.0);
    CHECK(sim.sensorPose(12.3).translation().norm() == 0.0);
}

TEST_CASE("a steering transition ramps the yaw rate into and out of the turns",
          "[sim][trajectory]") {
    // configs/sim/city_hard.yaml's corners: 5 m radius, taken at 3.5 m/s^2.
    CityConfig city;
    city.corner_radius = 5.0;
    const World world = buildCityWorld(city, 1);
    TrajectoryConfig tc;
    tc.lateral_acceleration = 3.5;
    struct Drive {
        double max_yaw_rate = 0.0, max_yaw_acceleration = 0.0;  // rad/s, rad/s^2
        double max_off_lane = 0.0, min_off_lane = 1e9;          // m from the lane centre
    };
    auto drive = [&](double transition) {
        tc.steering_transition = transition;
        const VehicleTrajectory v(world.route, world.route_start, tc, 60.0, 3);
        Drive d;
        const double dt = 0.1;
        double last_rate = 0.0;
        for (double t = dt; t < 60.0; t += dt) {
            const SE3 step = v.poseAt(t - dt).inverse() * v.poseAt(t);
            const double rate = std::atan2(step.rotation()(1, 0), step.rotation()(0, 0)) / dt;
            d.max_yaw_rate = std::max(d.max_yaw_rate, std::abs(rate));
            if (t > 1.5 * dt) {
                d.max_yaw_acceleration =
                    std::max(d.max_yaw_acceleration, std::abs(rate - last_rate) / dt);
            }
            last_rate = rate;
            const Eigen::Vector3d lane = world.route->position(world.route_start + v.distanceAt(t));
            const SE3 pose = v.poseAt(t);  // the sensor, sensor_height above the road point
            const Eigen::Vector3d road =
                pose.translation() - pose.rotation() * Eigen::Vector3d(0, 0, tc.sensor_height);
            const double off = (road - lane).head<2>().norm();
            d.max_off_lane = std::max(d.max_off_lane, off);
            d.min_off_lane = std::min(d.min_off_lane, off);
        }
        return d;
    };
    const Drive arcs = drive(0.0), ramped = drive(6.0);
    INFO("yaw rate " << arcs.max_yaw_rate << " / " << ramped.max_yaw_rate << " rad/s, yaw "
                     << "acceleration " << arcs.max_yaw_acceleration << " / "
                     << ramped.max_yaw_acceleration << " rad/s^2, off the lane "
                     << ramped.max_off_lane << " m");
    // The same turns (a 6 m ramp keeps most of a 90 deg turn's 48 deg/s) ...
    REQUIRE(arcs.max_yaw_rate > deg2rad(40.0));
    CHECK(ramped.max_yaw_rate > 0.8 * arcs.max_yaw_rate);
    // ... entered in about a second and not within two scans.
    CHECK(arcs.max_yaw_acceleration > 4.0);
    CHECK(ramped.max_yaw_acceleration < 0.5 * arcs.max_yaw_acceleration);
    // On the straights the car is on the lane centre; in the turns it cuts in by centimetres
    // to decimetres (L^2 / 24 R = 0.3 m for a box filter of an arc).
    CHECK(ramped.min_off_lane < 1e-6);
    CHECK(ramped.max_off_lane < 0.5);
    CHECK(arcs.max_off_lane < 1e-6);
}
