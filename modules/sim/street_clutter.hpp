#pragma once
// The small things on a sidewalk by the curb, 0.3 to 1.2 m: litter bins, bollards, short posts
// (parking meters), benches and utility cabinets. Close to the road they are what a LiDAR sees
// at a few metres, in few points, and what hides the ground and the facades behind them.

#include <Eigen/Core>

#include "sim/mesh_builder.hpp"
#include "sim/random.hpp"

namespace lidarmesh::sim {

enum class ClutterKind { kBin, kBollard, kPost, kBench, kCabinet };

struct ClutterObject {
    ClutterKind kind = ClutterKind::kBin;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  // along the curb, across it, height [m]

    // Of the circle around its footprint, for keeping other objects clear of it.
    double radius() const { return 0.5 * size.head<2>().norm(); }
};

// A kind and a size drawn from `rng`.
ClutterObject randomClutter(Rng& rng);

// `object` standing at `ground`, its x along `heading` (the curb's direction), the street on
// its right (local -y): a bench's back is to the buildings.
void addClutter(MeshBuilder& b, const ClutterObject& object, const Eigen::Vector3d& ground,
                double heading);

}  // namespace lidarmesh::sim
