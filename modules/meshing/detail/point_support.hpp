#pragma once
// How well the input points support each vertex of a reconstruction: the count of input
// points within a radius (pcl::Poisson's density), and the distance to the nearest one (to
// trim extrapolated surface). A nanoflann kd-tree over the input, queries in parallel (TBB).

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh::meshing_detail {

class PointSupport {
public:
    // `points` must outlive this object and stay unchanged.
    explicit PointSupport(const std::vector<Eigen::Vector3d>& points);
    ~PointSupport();
    PointSupport(const PointSupport&) = delete;
    PointSupport& operator=(const PointSupport&) = delete;

    // For each query, the number of points strictly within `radius`; a query with none gets
    // minus its distance to the nearest point instead, so that unsupported vertices still rank
    // by how far they reach out (a quantile over many tied zeros would prune nothing).
    std::vector<double> supportDensity(const std::vector<Eigen::Vector3d>& queries,
                                       double radius) const;
    // For each query, whether some point lies within `radius`.
    std::vector<bool> anyWithin(const std::vector<Eigen::Vector3d>& queries, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lidarmesh::meshing_detail
