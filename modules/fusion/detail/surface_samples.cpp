#include "fusion/detail/surface_samples.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "core/radix_sort.hpp"

namespace lidarmesh::fusion_detail {

namespace {

constexpr int kIndexBits = 21;

std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

std::uint64_t triangleKey(const Eigen::Vector3i& t) {
    std::array<int, 3> v{t[0], t[1], t[2]};
    std::sort(v.begin(), v.end());
    return (static_cast<std::uint64_t>(v[0]) << (2 * kIndexBits)) |
           (static_cast<std::uint64_t>(v[1]) << kIndexBits) | static_cast<std::uint64_t>(v[2]);
}

}  // namespace

bool MeshParts::fits(std::size_t vertices) { return vertices < (std::size_t{1} << kIndexBits); }

MeshParts::MeshParts(const TriangleMesh& mesh) {
    const bool keyed = fits(mesh.vertices.size());
    if (keyed) triangles_.reserve(mesh.triangles.size());
    edges_.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        if (keyed) triangles_.push_back(triangleKey(t));
        for (int k = 0; k < 3; ++k) edges_.push_back(edgeKey(t[k], t[(k + 1) % 3]));
    }
    radixSort(triangles_);
    radixSort(edges_);
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
}

Eigen::Vector3i MeshParts::triangleVertices(std::uint64_t key) {
    constexpr std::uint64_t mask = (std::uint64_t{1} << kIndexBits) - 1;
    return {static_cast<int>(key >> (2 * kIndexBits)), static_cast<int>((key >> kIndexBits) & mask),
            static_cast<int>(key & mask)};
}

std::pair<int, int> MeshParts::edgeVertices(std::uint64_t key) {
    return {static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)};
}

std::vector<Eigen::Vector3d> surfaceSamples(const TriangleMesh& from, const MeshParts& from_parts,
                                            const MeshParts* other,
                                            const std::vector<bool>& from_vertex_shared) {
    const auto& p = from.vertices;
    // The keys of `from` that `other` lacks: one merge of two sorted lists.
    auto unshared = [](const std::vector<std::uint64_t>& mine,
                       const std::vector<std::uint64_t>& theirs) {
        std::vector<std::uint64_t> left;
        std::set_difference(mine.begin(), mine.end(), theirs.begin(), theirs.end(),
                            std::back_inserter(left));
        return left;
    };
    const std::vector<std::uint64_t> edges =
        other ? unshared(from_parts.edges(), other->edges()) : from_parts.edges();
    const std::vector<std::uint64_t> triangles =
        other ? unshared(from_parts.triangles(), other->triangles()) : std::vector<std::uint64_t>{};
    std::vector<Eigen::Vector3d> samples;
    samples.reserve(p.size() + edges.size() + (other ? triangles.size() : from.triangles.size()));
    for (std::size_t v = 0; v < p.size(); ++v) {
        if (other && v < from_vertex_shared.size() && from_vertex_shared[v]) continue;
        samples.push_back(p[v]);
    }
    for (const std::uint64_t key : edges) {
        const auto [a, b] = MeshParts::edgeVertices(key);
        samples.push_back(0.5 * (p[a] + p[b]));
    }
    auto centroid = [&p](const Eigen::Vector3i& t) { return (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0; };
    if (!other) {
        for (const auto& t : from.triangles) samples.push_back(centroid(t));
    }
    for (const std::uint64_t key : triangles) {
        samples.push_back(centroid(MeshParts::triangleVertices(key)));
    }
    return samples;
}

SurfaceIndex distanceIndex(const TriangleMesh& to, double limit, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi) {
    std::vector<double> extents(to.triangles.size());
    for (std::size_t i = 0; i < extents.size(); ++i) {
        const auto& t = to.triangles[i];
        const Eigen::Vector3d a = to.vertices[t[0]], b = to.vertices[t[1]], c = to.vertices[t[2]];
        extents[i] = (a.cwiseMax(b).cwiseMax(c) - a.cwiseMin(b).cwiseMin(c)).maxCoeff();
    }
    double cell = 2.0 * limit;
    if (!extents.empty()) {
        std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
        cell = std::max(cell, 2.0 * extents[extents.size() / 2]);
    }
    std::vector<int> ids(to.triangles.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    return SurfaceIndex(to, ids, limit, lo, hi, cell);
}

double farthestSample(const std::vector<Eigen::Vector3d>& samples, const SurfaceIndex& index) {
    // Once one sample is beyond the limit the answer is +infinity: every task stops.
    std::atomic<bool> beyond{false};
    const double worst = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, samples.size(), 4096), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double worst) {
            if (beyond.load(std::memory_order_relaxed)) return worst;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                // A sample nearer than the worst so far cannot change the result, so its
                // search may stop at the first triangle that near (the result stays exact).
                const double best = index.nearestSquaredDistance(samples[i], worst);
                if (!std::isfinite(best)) {
                    beyond.store(true, std::memory_order_relaxed);
                    return worst;
                }
                worst = std::max(worst, best);
            }
            return worst;
        },
        [](double a, double b) { return std::max(a, b); });
    return beyond.load() ? std::numeric_limits<double>::infinity() : std::sqrt(worst);
}

}  // namespace lidarmesh::fusion_detail
