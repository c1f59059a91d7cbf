#include "eval/map_consistency.hpp"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "core/kdtree.hpp"

namespace lidarmesh {

namespace {

// A nanoflann result set that sums the neighbours' coordinates and their outer products about
// the query (no list of neighbours is built: a 30 cm ball holds thousands of map points).
struct MomentResult {
    const std::vector<Eigen::Vector3d>& points;
    Eigen::Vector3d query;
    double radius2;
    std::size_t count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    std::size_t size() const { return count; }
    bool full() const { return true; }
    bool addPoint(double dist2, std::size_t index) {
        if (dist2 >= radius2) return true;
        const Eigen::Vector3d d = points[index] - query;  // about the query: no cancellation
        ++count;
        sum += d;
        outer += d * d.transpose();
        return true;
    }
    double worstDist() const { return radius2; }
};

struct Sums {
    double entropy = 0.0, plane_variance = 0.0;
    std::size_t evaluated = 0;
};

}  // namespace

ConsistencyMetrics evaluateConsistency(const std::vector<Eigen::Vector3d>& map,
                                       const ConsistencyConfig& config) {
    ConsistencyMetrics m;
    m.map_points = map.size();
    if (map.empty()) throw DataError("map consistency: the aggregated map has no points");
    const KdTree3d tree(map);
    const std::size_t stride =
        std::max<std::size_t>(1, map.size() / static_cast<std::size_t>(config.samples));
    const std::size_t queries = (map.size() + stride - 1) / stride;
    const double log_2pie = std::log(2.0 * M_PI * std::exp(1.0));
    // Per query, then summed in order: the same figures whatever the thread count.
    std::vector<double> entropy(queries, 0.0), plane_variance(queries, 0.0);
    std::vector<char> evaluated(queries, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries, 256),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t q = range.begin(); q != range.end(); ++q) {
                              const Eigen::Vector3d& p = map[q * stride];
                              MomentResult r{map, p, config.radius * config.radius};
                              tree.search(p, r);
                              if (r.count < static_cast<std::size_t>(config.min_neighbours))
                                  continue;
                              const double n = static_cast<double>(r.count);
                              const Eigen::Vector3d mean = r.sum / n;
                              const Eigen::Matrix3d sigma = r.outer / n - mean * mean.transpose();
                              const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(
                                  sigma, Eigen::EigenvaluesOnly);
                              const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
                              if (!(lambda[0] > 0.0)) continue;
                              entropy[q] = 0.5 * (3.0 * log_2pie + std::log(lambda.prod()));
                              plane_variance[q] = lambda[0];
                              evaluated[q] = 1;
                          }
                      });
    Sums total;
    for (std::size_t q = 0; q < queries; ++q) {
        if (!evaluated[q]) continue;
        total.entropy += entropy[q];
        total.plane_variance += plane_variance[q];
        ++total.evaluated;
    }
    if (total.evaluated == 0) {
        throw DataError("map consistency: no map point has " +
                        std::to_string(config.min_neighbours) + " neighbours within " +
                        std::to_string(config.radius) + " m; use a larger radius");
    }
    m.evaluated_points = total.evaluated;
    m.mean_map_entropy = total.entropy / static_cast<double>(total.evaluated);
    m.mean_plane_variance = total.plane_variance / static_cast<double>(total.evaluated);
    return m;
}

}  // namespace lidarmesh
