#pragma once
// world: city - a Mai-City-like town (Vizzo et al. 2021, Sec. IV-A: CARLA scans of an urban
// block). A grid of 5 x 5 blocks: raised sidewalks with curbs, rows of buildings with windows,
// doors and balconies, street lamps, signs, trees, fences and parked cars. The vehicle drives an
// L-shaped loop around 8 of the blocks, 2 (block_length + block_depth) x 3 long (1.2 km by
// default: every KITTI segment length from 100 to 800 m fits), counter-clockwise on the right
// lane. Moving cars, if any, drive the opposite lane; clutter, if any, stands on the sidewalks
// by the curbs (sim/street_clutter.hpp).

#include <cstdint>

#include "core/config.hpp"
#include "sim/world.hpp"

namespace lidarmesh::sim {

struct CityConfig : lidarmesh::Config<CityConfig> {
    double block_length = 110.0;  // street spacing along x, m
    double block_depth = 90.0;    // street spacing along y, m
    double street_width = 14.0;   // curb to curb: two lanes and two parking lanes
    double sidewalk_width = 3.5;
    double curb_height = 0.15;
    double building_depth = 14.0;
    int min_floors = 2;
    int max_floors = 6;
    double parked_cars = 0.5;    // fraction of the parking lanes of the loop's streets in use
    double tree_spacing = 16.0;  // m between street trees (0 = none)
    double lamp_spacing = 30.0;  // m between street lamps (0 = none)
    double corner_radius = 7.0;  // of the vehicle's path through the turns
    int moving_cars = 0;         // cars driving the opposite lane (dynamic objects)
    double moving_car_speed = 8.0;
    double clutter = 0.0;  // small objects by the curb per 100 m of street side (0 = none)

    template <class V>
    void fields(V& v) {
        v("block_length", block_length, "street spacing along x [m]");
        v("block_depth", block_depth, "street spacing along y [m]");
        v("street_width", street_width, "curb to curb [m]");
        v("sidewalk_width", sidewalk_width, "[m]");
        v("curb_height", curb_height, "[m]");
        v("building_depth", building_depth, "[m]");
        v("min_floors", min_floors, "");
        v("max_floors", max_floors, "");
        v("parked_cars", parked_cars, "fraction of the parking lanes occupied [0, 1]");
        v("tree_spacing", tree_spacing, "street trees every ... m, 0 = none");
        v("lamp_spacing", lamp_spacing, "street lamps every ... m, 0 = none");
        v("corner_radius", corner_radius, "radius of the vehicle's turns [m]");
        v("moving_cars", moving_cars, "cars driving the opposite lane (dynamic objects)");
        v("moving_car_speed", moving_car_speed, "[m/s]");
        v("clutter", clutter, "small objects by the curb per 100 m of street side, 0 = none");
    }
    void validate(const ConfigNode& node) const;
};

World buildCityWorld(const CityConfig& config, std::uint64_t seed);

}  // namespace lidarmesh::sim
