#pragma once
// A simulated sequence in memory: the world, its BVH, the sensor and its trajectory. Frames
// are computed on demand and independently (frame i's noise comes from its own seed), so
// tests and experiments can take any frame without simulating the ones before.

#include <cstddef>
#include <memory>

#include "core/se3.hpp"
#include "raycast/embree_scene.hpp"
#include "sim/sensor_model.hpp"
#include "sim/simulation_config.hpp"
#include "sim/vehicle_trajectory.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

// The world named by config.world, built from its section and the seed.
World buildWorld(const SimulationConfig& config);
// The sensor named by config.sensor.
std::unique_ptr<SensorModel> makeSensor(const SimulationConfig& config);

class Simulator {
public:
    explicit Simulator(const SimulationConfig& config);

    const SimulationConfig& config() const { return config_; }
    const World& world() const { return world_; }
    const EmbreeScene& staticScene() const { return *scene_; }
    const SensorModel& sensor() const { return *sensor_; }

    std::size_t numFrames() const { return static_cast<std::size_t>(config_.frames); }
    double frameTime(std::size_t i) const { return static_cast<double>(i) * sensor_->period(); }
    // Sensor to world at time t; frame i is taken from sensorPose(frameTime(i)) onwards.
    SE3 sensorPose(double t) const { return trajectory_.poseAt(t); }
    double distanceAt(double t) const { return trajectory_.distanceAt(t); }

    // Frame i as the sensor records it (noise, dropouts, motion distortion as configured).
    Measurement frame(std::size_t i) const;
    // The same into `out`, reusing its memory (see SensorModel::measure).
    void frame(std::size_t i, Measurement& out) const;
    // Frame i's noise-free dense pass (ground_truth.dense_factor times finer).
    void densePass(std::size_t i, Measurement& out) const;

private:
    void measure(const SensorModel& sensor, std::size_t i, Measurement& out) const;

    SimulationConfig config_;
    World world_;
    std::unique_ptr<EmbreeScene> scene_;
    std::unique_ptr<SensorModel> sensor_;
    std::unique_ptr<SensorModel> dense_sensor_;
    VehicleTrajectory trajectory_;
};

}  // namespace lidarmesh::sim
