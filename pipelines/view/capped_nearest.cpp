#include "pipelines/view/capped_nearest.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/radix_sort.hpp"

namespace lidarmesh::view {

CappedNearest::CappedNearest(const std::vector<Eigen::Vector3d>& points, double cap) : cap_(cap) {
    if (!(cap > 0.0)) throw ConfigError("the ground-truth distance cap must be > 0 m");
    if (points.empty()) return;
    if (points.size() >= std::numeric_limits<std::uint32_t>::max()) {
        throw DataError("ground truth of " + std::to_string(points.size()) +
                        " points: at most 2^32 - 1 can be indexed");
    }
    Eigen::Vector3d hi = points.front();
    lo_ = hi;
    for (const auto& p : points) {
        lo_ = lo_.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    for (int a = 0; a < 3; ++a) {
        size_[a] = static_cast<int>(std::floor((hi[a] - lo_[a]) / cap_)) + 1;
    }
    // (cell key, point index) packed into one word when both fit (a 600 m drive's 0.1 m cells
    // and 20 M points take 59 bits), sorted on the key's bits only: half the bytes moved by
    // each pass of the sort of (key, index) pairs.
    const std::uint64_t cells = keyOf(size_ - Eigen::Vector3i::Ones()) + 1;
    int index_bits = 1, key_bits = 1;
    while ((std::uint64_t{1} << index_bits) < points.size()) ++index_bits;
    while (key_bits < 64 && (std::uint64_t{1} << key_bits) < cells) ++key_bits;
    // Each point's cell, then the points in cell order.
    std::vector<std::uint64_t> cell_of(points.size());
    tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
        Eigen::Vector3i c;
        cellOf(points[i], c);
        cell_of[i] = keyOf(c);
    });
    std::vector<std::uint32_t> index(points.size());
    if (index_bits + key_bits <= 64) {
        std::vector<std::uint64_t> packed(points.size());
        tbb::parallel_for(std::size_t{0}, points.size(),
                          [&](std::size_t i) { packed[i] = (cell_of[i] << index_bits) | i; });
        radixSort(packed, [index_bits](std::uint64_t v) { return v >> index_bits; });
        const std::uint64_t mask = (std::uint64_t{1} << index_bits) - 1;
        tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
            cell_of[i] = packed[i] >> index_bits;
            index[i] = static_cast<std::uint32_t>(packed[i] & mask);
        });
    } else {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> order(points.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            order[i] = {cell_of[i], static_cast<std::uint32_t>(i)};
        }
        radixSort(order, [](const std::pair<std::uint64_t, std::uint32_t>& e) { return e.first; });
        for (std::size_t i = 0; i < order.size(); ++i) {
            cell_of[i] = order[i].first;
            index[i] = order[i].second;
        }
    }
    points_.resize(points.size());
    tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
        points_[i] = (points[index[i]] - lo_).cast<float>();
    });
    for (std::size_t i = 0; i < cell_of.size(); ++i) {
        if (i == 0 || cell_of[i] != cell_of[i - 1]) {
            keys_.push_back(cell_of[i]);
            start_.push_back(static_cast<std::uint32_t>(i));
        }
    }
    start_.push_back(static_cast<std::uint32_t>(cell_of.size()));
}

bool CappedNearest::cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& cell) const {
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
        const double c = std::floor((p[a] - lo_[a]) / cap_);
        // Clamped one cell beyond the grid: a query there still sees the border cells.
        cell[a] = static_cast<int>(std::clamp(c, -1.0, static_cast<double>(size_[a])));
        inside = inside && c >= 0.0 && c < size_[a];
    }
    return inside;
}

std::uint64_t CappedNearest::keyOf(const Eigen::Vector3i& cell) const {
    return (static_cast<std::uint64_t>(cell.x()) * static_cast<std::uint64_t>(size_.y()) +
            static_cast<std::uint64_t>(cell.y())) *
               static_cast<std::uint64_t>(size_.z()) +
           static_cast<std::uint64_t>(cell.z());
}

double CappedNearest::distance(const Eigen::Vector3d& p) const {
    if (points_.empty()) return cap_;
    Eigen::Vector3i c;
    cellOf(p, c);
    const Eigen::Vector3f q = (p - lo_).cast<float>();
    double best = cap_ * cap_;
    // The 3 x 3 columns of cells around p; in each, the cells z-1 .. z+1 have consecutive keys.
    const int z0 = std::max(c.z() - 1, 0), z1 = std::min(c.z() + 1, size_.z() - 1);
    if (z0 > z1) return cap_;
    for (int x = std::max(c.x() - 1, 0); x <= std::min(c.x() + 1, size_.x() - 1); ++x) {
        for (int y = std::max(c.y() - 1, 0); y <= std::min(c.y() + 1, size_.y() - 1); ++y) {
            const std::uint64_t first = keyOf({x, y, z0}), last = keyOf({x, y, z1});
            for (auto it = std::lower_bound(keys_.begin(), keys_.end(), first);
                 it != keys_.end() && *it <= last; ++it) {
                const std::size_t k = static_cast<std::size_t>(it - keys_.begin());
                for (std::uint32_t i = start_[k]; i < start_[k + 1]; ++i) {
                    best = std::min(best, static_cast<double>((points_[i] - q).squaredNorm()));
                }
            }
        }
    }
    return std::sqrt(best);
}

}  // namespace lidarmesh::view
