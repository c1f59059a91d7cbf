#pragma once
// The configuration of the nearest-point associations (point_map, voxel_hash,
// nearest_neighbor): PUMA's outlier gate sigma_d (Vizzo et al. 2021, Sec. III-B).

#include "core/config.hpp"

namespace lidarmesh {

struct GateConfig : Config<GateConfig> {
    double max_distance = 1.0;  // sigma_d, metres
    template <class V>
    void fields(V& v) {
        v("max_distance", max_distance, "outlier gate: pairs farther apart are dropped [m]");
    }
    void validate(const ConfigNode& node) const {
        require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
    }
};

}  // namespace lidarmesh
