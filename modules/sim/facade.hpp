#pragma once
// Building facades with the relief a LiDAR resolves: recessed windows and doors, balconies.

#include <Eigen/Core>

#include "sim/mesh_builder.hpp"
#include "sim/random.hpp"

namespace lidarmesh::sim {

// One building's facade style, drawn once per building so that all its sides match.
struct FacadeStyle {
    double floor_height = 3.2;
    double column_spacing = 3.0;  // centre-to-centre distance of window columns
    double window_width = 1.3;
    double window_height = 1.6;
    double sill_height = 0.9;          // above each floor
    double recess = 0.25;              // depth of windows and doors behind the wall
    double balcony_probability = 0.0;  // per window column, on every upper floor

    static FacadeStyle random(Rng& rng);
};

// The rectangle `width` x `height` in the vertical plane through `origin` (its bottom-left
// corner seen from outside) along the unit horizontal `along`; it faces along x up.
// Openings are cut into it and closed by panes `recess` behind the wall.
void addFacade(MeshBuilder& b, const Eigen::Vector3d& origin, const Eigen::Vector3d& along,
               double width, double height, const FacadeStyle& style, bool with_door, Rng& rng);

// The same rectangle without openings.
void addPlainWall(MeshBuilder& b, const Eigen::Vector3d& origin, const Eigen::Vector3d& along,
                  double width, double height);

}  // namespace lidarmesh::sim
