#include "meshing/detail/point_support.hpp"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/kdtree.hpp"

namespace lidarmesh::meshing_detail {

namespace {

// A nanoflann result set that only counts (no list of neighbours is built), optionally
// stopping at the first point found.
struct CountResult {
    double radius2;
    bool stop_at_first;
    std::size_t count = 0;
    std::size_t size() const { return count; }
    bool full() const { return true; }
    bool addPoint(double dist2, std::size_t) {
        if (dist2 < radius2) ++count;
        return !(stop_at_first && count > 0);
    }
    double worstDist() const { return radius2; }
};

}  // namespace

struct PointSupport::Impl {
    explicit Impl(const std::vector<Eigen::Vector3d>& points) : tree(points) {}
    template <class Out>
    void query(const std::vector<Eigen::Vector3d>& queries, double radius, bool stop_at_first,
               Out&& out) const {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t i = r.begin(); i < r.end(); ++i) {
                                  CountResult result{radius * radius, stop_at_first};
                                  tree.search(queries[i], result);
                                  out(i, result.count);
                              }
                          });
    }
    KdTree3d tree;
};

PointSupport::PointSupport(const std::vector<Eigen::Vector3d>& points)
    : impl_(std::make_unique<Impl>(points)) {}
PointSupport::~PointSupport() = default;

std::vector<double> PointSupport::supportDensity(const std::vector<Eigen::Vector3d>& queries,
                                                 double radius) const {
    std::vector<double> density(queries.size(), 0.0);
    impl_->query(queries, radius, false, [&](std::size_t i, std::size_t n) {
        if (n > 0 || impl_->tree.size() == 0) {
            density[i] = static_cast<double>(n);
            return;
        }
        std::size_t index = 0;
        double d2 = 0.0;
        impl_->tree.nearest(queries[i], index, d2);
        density[i] = -std::sqrt(d2);
    });
    return density;
}

std::vector<bool> PointSupport::anyWithin(const std::vector<Eigen::Vector3d>& queries,
                                          double radius) const {
    std::vector<char> any(queries.size(), 0);
    impl_->query(queries, radius, true, [&](std::size_t i, std::size_t n) { any[i] = n > 0; });
    return std::vector<bool>(any.begin(), any.end());
}

}  // namespace lidarmesh::meshing_detail
