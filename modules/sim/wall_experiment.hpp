#pragma once
// The PPM paper's experiment (Cahier et al. 2011, Sec. 5) as a simulation: a tof camera
// standing 1.3 m in front of the wall world for `frames` frames (the paper: 200). Frame i is
// Simulator::frame(i); the camera stays at sensorPose(0). No ground-truth cloud (the wall is
// the reference).

#include "sim/simulation_config.hpp"

namespace lidarmesh::sim {

inline SimulationConfig wallExperiment(int frames, int seed = 1) {
    SimulationConfig c;
    c.seed = seed;
    c.world = "wall";
    c.sensor = "tof";
    c.frames = frames;
    c.ground_truth.enabled = false;
    return c;
}

}  // namespace lidarmesh::sim
