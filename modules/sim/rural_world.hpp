#pragma once
// world: rural - a long two-lane country road through rolling terrain, like KITTI sequence 04:
// gentle curves and grades, ditches, fields and woods of trees and bushes, a farm house now
// and then, utility poles and stretches of guard rail. The terrain is a corridor of
// +-corridor_half_width around the road.

#include <cstdint>

#include "core/config.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

struct RuralConfig : lidarmesh::Config<RuralConfig> {
    double length = 3000.0;  // of the road, m
    double road_width = 7.0;
    double min_curve_radius = 300.0;  // m
    double max_grade = 0.04;          // of the road
    double terrain_relief = 4.0;      // amplitude of the hills beside the road, m
    double corridor_half_width = 80.0;
    double trees = 25.0;           // per 100 m of road
    double bushes = 12.0;          // per 100 m of road
    double house_spacing = 350.0;  // m between farm houses (0 = none)
    double pole_spacing = 50.0;    // m between utility poles (0 = none)

    template <class V>
    void fields(V& v) {
        v("length", length, "road length [m]");
        v("road_width", road_width, "[m]");
        v("min_curve_radius", min_curve_radius, "[m]");
        v("max_grade", max_grade, "steepest road grade (rise / run)");
        v("terrain_relief", terrain_relief, "amplitude of the hills beside the road [m]");
        v("corridor_half_width", corridor_half_width,
          "terrain modelled this far from the road [m]");
        v("trees", trees, "trees per 100 m of road");
        v("bushes", bushes, "bushes per 100 m of road");
        v("house_spacing", house_spacing, "m between farm houses, 0 = none");
        v("pole_spacing", pole_spacing, "m between utility poles, 0 = none");
    }
    void validate(const ConfigNode& node) const;
};

World buildRuralWorld(const RuralConfig& config, std::uint64_t seed);

}  // namespace lidarmesh::sim
