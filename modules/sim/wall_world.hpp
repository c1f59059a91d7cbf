#pragma once
// world: wall - the experiment of the PPM paper (Cahier et al. 2011, Sec. 5): a flat wall
// `distance` in front of a static sensor looking straight at it (along its x axis), 200
// frames. The wall is larger than any ToF field of view at that distance.

#include <cstdint>

#include "core/config.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

struct WallConfig : lidarmesh::Config<WallConfig> {
    double distance = 1.3;  // m, sensor to wall along the optical axis
    double width = 4.0;
    double height = 3.0;
    double tilt = 0.0;  // degrees about the vertical axis (0 = facing the sensor)

    template <class V>
    void fields(V& v) {
        v("distance", distance, "sensor to wall [m]");
        v("width", width, "[m]");
        v("height", height, "[m]");
        v("tilt", tilt, "rotation of the wall about the vertical [deg]");
    }
    void validate(const ConfigNode& node) const;
};

World buildWallWorld(const WallConfig& config, std::uint64_t seed);

}  // namespace lidarmesh::sim
