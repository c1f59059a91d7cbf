#include "eval/map_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include "core/error.hpp"
#include "core/kdtree.hpp"
#include "eval/doubled_surface.hpp"

namespace lidarmesh {

void MapMetricsConfig::validate(const ConfigNode& node) const {
    require(resolution >= 0.0, node, "resolution", ">= 0 (0 = no downsampling)", resolution);
    require(threshold > 0.0, node, "threshold", "> 0", threshold);
    require(truncation_accuracy > 0.0, node, "truncation_accuracy", "> 0", truncation_accuracy);
    require(truncation_completeness > 0.0, node, "truncation_completeness", "> 0",
            truncation_completeness);
    require(far_distance > 0.0, node, "far_distance", "> 0", far_distance);
    require(mesh_samples > 0, node, "mesh_samples", "> 0", mesh_samples);
    require(ghost_min > 0.0, node, "ghost_min", "> 0 m", ghost_min);
    require(ghost_max > ghost_min, node, "ghost_max", "> ghost_min", ghost_max);
    require(ghost_angle >= 0.0 && ghost_angle < 90.0, node, "ghost_angle", "in [0, 90) deg",
            ghost_angle);
    require(ghost_patch >= 0.0, node, "ghost_patch", ">= 0 m (0 = a point)", ghost_patch);
    require(ghost_density >= 0.0, node, "ghost_density", ">= 0 per m^2 (0 = off)", ghost_density);
}

namespace {

// SplitMix64 (Steele et al. 2014): a counter-based generator, so that sample j of a mesh
// depends only on (seed, j), not on the thread that draws it.
std::uint64_t splitMix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}
double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

constexpr int kKeyBits = 21;  // per axis: 2^21 voxels, 20 km at 1 cm
constexpr std::int64_t kKeyRange = std::int64_t{1} << kKeyBits;

// The 21 bits of v spread to every third bit: interleaving x, y, z gives the Morton (Z-order)
// key, whose order keeps neighbouring voxels close, so that the nearest-neighbour queries that
// follow in this order hit the same kd-tree nodes in cache.
std::uint64_t spreadBits(std::uint64_t v) {
    v &= 0x1FFFFFULL;
    v = (v | (v << 32)) & 0x1F00000000FFFFULL;
    v = (v | (v << 16)) & 0x1F0000FF0000FFULL;
    v = (v | (v << 8)) & 0x100F00F00F00F00FULL;
    v = (v | (v << 4)) & 0x10C30C30C30C30C3ULL;
    v = (v | (v << 2)) & 0x1249249249249249ULL;
    return v;
}

}  // namespace

std::vector<Eigen::Vector3d> sampleMeshUniformly(const TriangleMesh& mesh, std::size_t count,
                                                 unsigned seed,
                                                 std::vector<std::size_t>* triangle_of_sample) {
    mesh.validate("mesh to sample");
    const std::size_t n = mesh.triangles.size();
    // Open3D's sample_points_uniformly: triangle i receives round(N * c_i) - round(N * c_{i-1})
    // points, c_i the cumulative area fraction, so the count per triangle follows its area
    // without sampling noise.
    std::vector<double> cumulative(n);
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3i& t = mesh.triangles[i];
        const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        total += 0.5 * (b - a).cross(c - a).norm();
        cumulative[i] = total;
    }
    if (n == 0 || !(total > 0.0) || count == 0) return {};
    std::vector<std::size_t> first(n + 1, 0);
    const auto N = static_cast<double>(count);
    for (std::size_t i = 0; i < n; ++i) {
        first[i + 1] = i + 1 == n ? count
                                  : std::min(count, static_cast<std::size_t>(
                                                        std::llround(N * cumulative[i] / total)));
    }
    std::vector<Eigen::Vector3d> samples(count);
    if (triangle_of_sample) triangle_of_sample->assign(count, 0);
    const std::uint64_t base = splitMix64(seed);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const Eigen::Vector3i& t = mesh.triangles[i];
                const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
                const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
                const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
                for (std::size_t j = first[i]; j < first[i + 1]; ++j) {
                    // Uniform in the triangle (Osada et al. 2002, Eq. 1).
                    const double s = std::sqrt(unitInterval(splitMix64(base + 2 * j)));
                    const double u = unitInterval(splitMix64(base + 2 * j + 1));
                    samples[j] = (1.0 - s) * a + s * (1.0 - u) * b + s * u * c;
                    if (triangle_of_sample) (*triangle_of_sample)[j] = i;
                }
            }
        });
    return samples;
}

namespace {

using KeyedPoints = std::vector<std::pair<std::uint64_t, std::size_t>>;

// (Morton key of the voxel, index) of every point, sorted: the voxels in Morton order, each
// voxel's points in input order, so that nothing depends on the thread count. The grid is
// Open3D's voxel_down_sample grid: voxel (0,0,0) starts half a voxel below the minimum.
KeyedPoints sortByVoxel(const std::vector<Eigen::Vector3d>& points, double voxel) {
    Eigen::Vector3d lo = points.front(), hi = points.front();
    for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d origin = lo.array() - 0.5 * voxel;
    const Eigen::Vector3d extent = ((hi - origin) / voxel).array().floor();
    if (extent.maxCoeff() >= static_cast<double>(kKeyRange)) {
        throw DataError("the cloud spans " + std::to_string((hi - lo).maxCoeff()) +
                        " m, more than 2^21 voxels of " + std::to_string(voxel) +
                        " m; use a coarser resolution");
    }
    KeyedPoints keyed(points.size());
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, points.size(), 1 << 14),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const Eigen::Vector3d v = ((points[i] - origin) / voxel).array().floor();
                const auto x = static_cast<std::uint64_t>(v.x());
                const auto y = static_cast<std::uint64_t>(v.y());
                const auto z = static_cast<std::uint64_t>(v.z());
                keyed[i] = {spreadBits(x) | (spreadBits(y) << 1) | (spreadBits(z) << 2), i};
            }
        });
    tbb::parallel_sort(keyed.begin(), keyed.end());
    return keyed;
}

// The points in Morton order on a grid of 2^20 cells along the longest side: the same points,
// queried in an order that keeps consecutive queries close.
std::vector<Eigen::Vector3d> mortonOrdered(const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d lo = points.front(), hi = points.front();
    for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double side = (hi - lo).maxCoeff();
    if (!(side > 0.0)) return points;
    const KeyedPoints keyed = sortByVoxel(points, side / static_cast<double>(kKeyRange / 2));
    std::vector<Eigen::Vector3d> out(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) out[i] = points[keyed[i].second];
    return out;
}

}  // namespace

std::vector<Eigen::Vector3d> voxelMeanDownsample(const std::vector<Eigen::Vector3d>& points,
                                                 double voxel) {
    if (voxel <= 0.0 || points.empty()) return points;
    const KeyedPoints keyed = sortByVoxel(points, voxel);
    std::vector<Eigen::Vector3d> out;
    for (std::size_t begin = 0; begin < keyed.size();) {
        std::size_t end = begin;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        while (end < keyed.size() && keyed[end].first == keyed[begin].first) {
            sum += points[keyed[end].second];
            ++end;
        }
        out.push_back(sum / static_cast<double>(end - begin));
        begin = end;
    }
    return out;
}

namespace {

// Distance of every query point to its nearest neighbour in `cloud`.
std::vector<double> nearestDistances(const std::vector<Eigen::Vector3d>& queries,
                                     const std::vector<Eigen::Vector3d>& cloud) {
    const KdTree3d tree(cloud);
    std::vector<double> d(queries.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              std::size_t index = 0;
                              double squared = 0.0;
                              tree.nearest(queries[i], index, squared);
                              d[i] = std::sqrt(squared);
                          }
                      });
    return d;
}

}  // namespace

MapMetrics evaluateMap(const std::vector<Eigen::Vector3d>& reconstruction,
                       const std::vector<Eigen::Vector3d>& ground_truth,
                       const MapMetricsConfig& config) {
    if (reconstruction.empty()) throw DataError("map evaluation: the reconstruction has no points");
    if (ground_truth.empty()) throw DataError("map evaluation: the ground truth has no points");
    // The two directions side by side: a kd-tree is built on one thread, so building both at
    // once keeps two cores busy.
    // Without downsampling the points are still put in Morton order: queries in the input
    // order (e.g. samples scattered over large triangles) are several times slower.
    const auto prepare = [&](const std::vector<Eigen::Vector3d>& points) {
        return config.resolution > 0.0 ? voxelMeanDownsample(points, config.resolution)
                                       : mortonOrdered(points);
    };
    std::vector<Eigen::Vector3d> rec, gt;
    tbb::parallel_invoke([&] { rec = prepare(reconstruction); },
                         [&] { gt = prepare(ground_truth); });
    std::vector<double> d_acc, d_com;
    tbb::parallel_invoke([&] { d_acc = nearestDistances(rec, gt); },
                         [&] { d_com = nearestDistances(gt, rec); });

    MapMetrics m;
    m.reconstruction_points = rec.size();
    m.ground_truth_points = gt.size();
    double acc_sum = 0.0, acc_squares = 0.0, com_sum = 0.0, com_squares = 0.0;
    std::size_t kept = 0, precise = 0, recalled = 0, far = 0;
    for (const double d : d_acc) {
        if (!(d < config.truncation_accuracy)) continue;
        ++kept;
        acc_sum += d;
        acc_squares += d * d;
        if (d < config.threshold) ++precise;
    }
    for (const double raw : d_com) {
        if (raw > config.far_distance) ++far;
        const double d = std::min(raw, config.truncation_completeness);
        com_sum += d;
        com_squares += d * d;
        if (d < config.threshold) ++recalled;
    }
    const auto n_gt = static_cast<double>(gt.size());
    m.completeness = com_sum / n_gt;
    m.recall = 100.0 * static_cast<double>(recalled) / n_gt;
    m.far_fraction = 100.0 * static_cast<double>(far) / n_gt;
    if (kept > 0) {
        const auto n = static_cast<double>(kept);
        m.accuracy = acc_sum / n;
        m.precision = 100.0 * static_cast<double>(precise) / n;
        m.chamfer_l2 = std::sqrt(0.5 * (acc_squares / n + com_squares / n_gt));
    } else {
        m.accuracy = m.chamfer_l2 = std::numeric_limits<double>::quiet_NaN();
    }
    m.chamfer_l1 = 0.5 * (m.accuracy + m.completeness);
    const double pr = m.precision + m.recall;
    m.fscore = pr > 0.0 ? 2.0 * m.precision * m.recall / pr : 0.0;
    return m;
}

MapMetrics evaluateMesh(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& ground_truth,
                        const MapMetricsConfig& config) {
    const std::vector<Eigen::Vector3d> samples =
        sampleMeshUniformly(mesh, static_cast<std::size_t>(std::max(config.mesh_samples, 0)),
                            static_cast<unsigned>(config.seed));
    if (samples.empty()) {
        throw DataError("map evaluation: the mesh has no triangle with a positive area (" +
                        std::to_string(mesh.triangles.size()) + " triangles)");
    }
    MapMetrics m = evaluateMap(samples, ground_truth, config);
    if (config.ghost_density > 0.0) {
        const DoubledSurface d = evaluateDoubledSurface(mesh, config);
        m.doubled_surface = d.percent;
        m.doubled_area = d.doubled_area;
        m.mesh_area = d.mesh_area;
    }
    return m;
}

}  // namespace lidarmesh
