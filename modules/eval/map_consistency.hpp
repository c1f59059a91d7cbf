#pragma once
// How crisp the map is that a trajectory builds from its scans, without ground truth:
// - mean map entropy (Razlaw, Droeschel, Holz and Behnke, "Evaluation of registration methods
//   for sparse 3D laser scans", ECMR 2015): for a map point with neighbours within `radius`
//   of sample covariance Sigma, h = 0.5 ln det(2 pi e Sigma), averaged over the map points;
// - mean plane variance (ibid.): the smallest eigenvalue of Sigma, the spread across the
//   local plane, averaged likewise.
// Misregistered scans smear walls and ground into thicker layers, so both grow with drift.
// Lower is better; both compare trajectories of the same scans with the same settings only.
//
// The map is every `every`-th scan, its points within `max_range` of the sensor, moved by its
// pose. Entropy is evaluated at up to `samples` of the map's points (an even stride through
// them, so the result is deterministic), each against every map point within `radius`; points
// with fewer than `min_neighbours` neighbours (or a singular covariance) are left out.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/config.hpp"

namespace lidarmesh {

struct ConsistencyConfig : lidarmesh::Config<ConsistencyConfig> {
    double radius = 0.3;      // metres, as Razlaw et al.
    int every = 1;            // scans
    double max_range = 50.0;  // metres, 0 = all
    int samples = 200000;     // evaluated points
    int min_neighbours = 10;  // including the point itself
    template <class V>
    void fields(V& v) {
        v("radius", radius, "neighbourhood radius of each evaluated point [m]");
        v("every", every, "use every k-th scan");
        v("max_range", max_range, "use the points within this range of the sensor [m], 0 = all");
        v("samples", samples, "evaluate at most this many map points (an even stride)");
        v("min_neighbours", min_neighbours, "skip points with fewer neighbours than this");
    }
    void validate(const ConfigNode& node) const {
        require(radius > 0.0, node, "radius", "> 0 m", radius);
        require(every >= 1, node, "every", ">= 1", every);
        require(max_range >= 0.0, node, "max_range", ">= 0 m (0 = all)", max_range);
        require(samples >= 1, node, "samples", ">= 1", samples);
        require(min_neighbours >= 4, node, "min_neighbours", ">= 4 (a 3-D covariance)",
                min_neighbours);
    }
};

struct ConsistencyMetrics {
    double mean_map_entropy = 0.0;     // nats
    double mean_plane_variance = 0.0;  // m^2
    std::size_t map_points = 0, evaluated_points = 0;
};

// Of the aggregated map (world frame). DataError if no point has enough neighbours.
ConsistencyMetrics evaluateConsistency(const std::vector<Eigen::Vector3d>& map,
                                       const ConsistencyConfig& config);

}  // namespace lidarmesh
