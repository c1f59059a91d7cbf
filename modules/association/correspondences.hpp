#pragma once
// Source-to-target pairs found by an association stage, in the world frame.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

struct Correspondences {
    std::vector<int> source;              // index of the source point
    std::vector<Eigen::Vector3d> target;  // matched target point q
    std::vector<Eigen::Vector3d> normal;  // target normal at q (zero when unknown)

    std::size_t size() const { return source.size(); }
    void clear() {
        source.clear();
        target.clear();
        normal.clear();
    }
    void reserve(std::size_t n) {
        source.reserve(n);
        target.reserve(n);
        normal.reserve(n);
    }
    void add(int s, const Eigen::Vector3d& q, const Eigen::Vector3d& n) {
        source.push_back(s);
        target.push_back(q);
        normal.push_back(n);
    }
};

}  // namespace lidarmesh
