#pragma once
// The distance from a point to the nearest ground-truth point, exact below a cap and the cap
// above it: what the page's error colours need, as they saturate at 10 cm
// (web/js/scene_view.js, ERROR_SCALE_M). A grid of cells as large as the cap holds every
// point within the cap of a query in the query's cell and its 26 neighbours.
//
// Why not the kd-tree: building nanoflann's tree over a 600-frame drive's 9.8 M ground-truth
// points was 2.5 of the server's 3.8 s before the page could draw; the grid is one parallel
// pass for the keys and one radix sort (core/radix_sort.hpp).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh::view {

class CappedNearest {
public:
    CappedNearest(const std::vector<Eigen::Vector3d>& points, double cap);

    // min(cap, distance to the nearest point); the cap if there are no points.
    double distance(const Eigen::Vector3d& p) const;
    std::size_t size() const { return points_.size(); }
    double cap() const { return cap_; }

private:
    bool cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& cell) const;  // false: outside
    std::uint64_t keyOf(const Eigen::Vector3i& cell) const;

    double cap_;
    Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
    Eigen::Vector3i size_ = Eigen::Vector3i::Zero();  // cells an axis
    std::vector<std::uint64_t> keys_;                 // occupied cells, sorted
    std::vector<std::uint32_t> start_;                // cell k's points: [start_[k], start_[k+1])
    std::vector<Eigen::Vector3f> points_;             // by cell, relative to lo_
};

}  // namespace lidarmesh::view
