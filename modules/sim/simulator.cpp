#include "sim/simulator.hpp"

#include "core/error.hpp"
#include "sim/city_world.hpp"
#include "sim/frame_scene.hpp"
#include "sim/random.hpp"
#include "sim/rural_world.hpp"
#include "sim/spinning_lidar.hpp"
#include "sim/tof_camera.hpp"
#include "sim/wall_world.hpp"

namespace lidarmesh::sim {

World buildWorld(const SimulationConfig& config) {
    const auto seed = static_cast<std::uint64_t>(config.seed);
    if (config.world == "city") return buildCityWorld(config.city, seed);
    if (config.world == "rural") return buildRuralWorld(config.rural, seed);
    if (config.world == "wall") return buildWallWorld(config.wall, seed);
    throw ConfigError("unknown world '" + config.world + "'; valid worlds: city, rural, wall");
}

std::unique_ptr<SensorModel> makeSensor(const SimulationConfig& config) {
    if (config.sensor == "hdl64") {
        return std::make_unique<SpinningLidar>(SpinningLidar::hdl64Elevations(), config.lidar);
    }
    if (config.sensor == "lidar") {
        const LidarConfig& l = config.lidar;
        return std::make_unique<SpinningLidar>(
            SpinningLidar::uniformElevations(l.beams, l.fov_up, l.fov_down), l);
    }
    if (config.sensor == "tof") return std::make_unique<TofCamera>(config.tof);
    throw ConfigError("unknown sensor '" + config.sensor + "'; valid sensors: hdl64, lidar, tof");
}

namespace {
VehicleTrajectory makeTrajectory(const World& world, const SimulationConfig& config,
                                 double duration) {
    if (!world.route) return VehicleTrajectory::stationary(world.static_sensor_pose);
    return VehicleTrajectory(
        world.route, world.route_start + config.trajectory.start, config.trajectory, duration,
        deriveSeed(static_cast<std::uint64_t>(config.seed), kTrajectoryStream));
}
}  // namespace

Simulator::Simulator(const SimulationConfig& config)
    : config_(config),
      world_(buildWorld(config)),
      scene_(std::make_unique<EmbreeScene>(world_.static_mesh)),
      sensor_(makeSensor(config)),
      dense_sensor_(sensor_->densePass(config.ground_truth.dense_factor)),
      trajectory_(makeTrajectory(world_, config, (config.frames + 1) * sensor_->period())) {}

void Simulator::measure(const SensorModel& sensor, std::size_t i, Measurement& out) const {
    const double t0 = frameTime(i);
    const FrameScene scene(*scene_, world_, t0);
    Rng rng(deriveSeed(static_cast<std::uint64_t>(config_.seed), kSensorNoiseStream, i));
    sensor.measure(
        scene, [this](double t) { return trajectory_.poseAt(t); }, t0, rng, out);
}

Measurement Simulator::frame(std::size_t i) const {
    Measurement m;
    frame(i, m);
    return m;
}

void Simulator::frame(std::size_t i, Measurement& out) const { measure(*sensor_, i, out); }

void Simulator::densePass(std::size_t i, Measurement& out) const {
    measure(*dense_sensor_, i, out);
}

}  // namespace lidarmesh::sim
