#include "sim/simulation_config.hpp"

namespace lidarmesh::sim {

void GroundTruthConfig::validate(const ConfigNode& node) const {
    require(spacing >= 0.002 && spacing <= 10.0, node, "spacing", "in [0.002, 10] m", spacing);
    require(cell >= spacing && cell <= 100.0, node, "cell", "in [spacing, 100] m", cell);
    require(dense_factor >= 1 && dense_factor <= 8, node, "dense_factor", "in [1, 8]",
            dense_factor);
    require(dense_every >= 0, node, "dense_every", ">= 0", dense_every);
    require(max_range >= 0.0, node, "max_range", ">= 0 (0 = the sensor's range)", max_range);
}

void SimulationConfig::validate(const ConfigNode& node) const {
    require(seed >= 0, node, "seed", ">= 0", seed);
    require(frames >= 1 && frames <= 1000000, node, "frames", "in [1, 1000000]", frames);
    require(!(lidar.motion_distortion && sensor == "tof"), node, "lidar",
            "without motion_distortion for sensor: tof (a ToF camera has a global shutter)",
            std::string("motion_distortion: true"));
}

SimulationConfig readSimulationConfig(const ConfigNode& node) {
    return SimulationConfig::fromYaml(node, {"summary"});
}

YAML::Node SimulationConfig::resolvedYaml() const {
    YAML::Node all = toYaml();
    YAML::Node out(YAML::NodeType::Map);
    for (const char* key : {"seed", "frames", "world", "sensor"}) out[key] = all[key];
    out[world] = all[world];
    const std::string sensor_section = isLidar() ? "lidar" : "tof";
    out[sensor_section] = all[sensor_section];
    if (world != "wall") out["trajectory"] = all["trajectory"];
    out["ground_truth"] = all["ground_truth"];
    return out;
}

}  // namespace lidarmesh::sim
