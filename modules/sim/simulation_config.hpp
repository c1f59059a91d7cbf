#pragma once
// Everything that defines a simulated sequence. With the seed it fixes every output byte:
// simulation.yaml, written beside the data, reads back into the same configuration.
//
//   seed: 1
//   frames: 300
//   world: city          # city | rural | wall
//   sensor: hdl64        # hdl64 | lidar | tof
//   city: {...}          # the section of the chosen world (sim/city_world.hpp, ...)
//   lidar: {...}         # hdl64 and lidar (sim/spinning_lidar.hpp); tof: {...} for tof
//   trajectory: {...}    # sim/vehicle_trajectory.hpp (a wall's sensor stands still)
//   ground_truth: {...}

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "sim/city_world.hpp"
#include "sim/rural_world.hpp"
#include "sim/spinning_lidar.hpp"
#include "sim/tof_camera.hpp"
#include "sim/vehicle_trajectory.hpp"
#include "sim/wall_world.hpp"

namespace lidarmesh::sim {

struct GroundTruthConfig : lidarmesh::Config<GroundTruthConfig> {
    bool enabled = true;
    double spacing = 0.05;  // m between ground-truth points (400 a square metre)
    double cell = 0.5;      // m: a hit marks this cube around it as seen
    int dense_factor = 2;   // the dense pass is this much finer in each direction (128 beams)
    int dense_every = 5;    // frames between dense passes; 0 = only the scans' own rays
    // Keep only surface within this distance of a sensor position that saw it: the ground
    // truth of a map that uses points up to this range (PUMA's range image: 50 m). 0 = the
    // sensor's own range.
    double max_range = 0.0;

    template <class V>
    void fields(V& v) {
        v("enabled", enabled, "write ground_truth.ply");
        v("spacing", spacing, "distance between ground-truth points [m]");
        v("cell", cell, "a ray hit marks this cube around it as observed [m]");
        v("dense_factor", dense_factor, "the dense pass is this many times finer per direction");
        v("dense_every", dense_every, "frames between dense passes, 0 = none");
        v("max_range", max_range, "keep surface seen from within this range [m], 0 = sensor's");
    }
    void validate(const ConfigNode& node) const;
};

struct SimulationConfig : lidarmesh::Config<SimulationConfig> {
    int seed = 1;
    int frames = 300;
    std::string world = "city";
    std::string sensor = "hdl64";
    CityConfig city;
    RuralConfig rural;
    WallConfig wall;
    LidarConfig lidar;
    TofConfig tof;
    TrajectoryConfig trajectory;
    GroundTruthConfig ground_truth;

    template <class V>
    void fields(V& v) {
        v("seed", seed, "random seed: the same seed gives the same bytes");
        v("frames", frames, "number of scans");
        v("world", world, Choices{"city", "rural", "wall"}, "the simulated world");
        v("sensor", sensor, Choices{"hdl64", "lidar", "tof"},
          "hdl64: KITTI's Velodyne; lidar: lidar.beams evenly spread; tof: SwissRanger camera");
        v("city", city, "world: city");
        v("rural", rural, "world: rural");
        v("wall", wall, "world: wall");
        v("lidar", lidar, "sensor: hdl64 and lidar");
        v("tof", tof, "sensor: tof");
        v("trajectory", trajectory, "the vehicle (city and rural)");
        v("ground_truth", ground_truth, "the dense ground-truth cloud");
    }
    void validate(const ConfigNode& node) const;

    bool isLidar() const { return sensor != "tof"; }
    double period() const { return 1.0 / (isLidar() ? lidar.rate : tof.rate); }
    // toYaml() without the sections of the worlds and sensors not chosen.
    YAML::Node resolvedYaml() const;
};

// A configuration file or a simulation.yaml (whose `summary` section is skipped).
SimulationConfig readSimulationConfig(const ConfigNode& node);

}  // namespace lidarmesh::sim
