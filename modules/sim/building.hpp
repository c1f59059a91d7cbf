#pragma once
// A city building: an axis-aligned block with a flat roof whose street sides get facades.

#include <array>

#include <Eigen/Core>

#include "sim/facade.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/random.hpp"

namespace lidarmesh::sim {

struct Building {
    enum Side { South = 0, East = 1, North = 2, West = 3 };  // outward -y, +x, +y, -x

    Eigen::Vector2d min, max;  // footprint
    double base = 0.0;         // ground height
    double height = 10.0;
    FacadeStyle style;
    std::array<bool, 4> facade{};  // sides with windows (the others are plain walls)
    int door_side = -1;            // the side with the entrance, or -1

    // The side whose outward normal is closest to `outward` (horizontal).
    static Side sideFacing(const Eigen::Vector2d& outward);
};

void addBuilding(MeshBuilder& b, const Building& building, Rng& rng);

}  // namespace lidarmesh::sim
