#pragma once
// A 3-D kd-tree over a std::vector<Eigen::Vector3d>, without copying the points (nanoflann,
// header-only; its dataset adaptor reads our vector in place). The vector must outlive the
// tree and stay unchanged.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace lidarmesh {

class KdTree3d {
public:
    explicit KdTree3d(const std::vector<Eigen::Vector3d>& points)
        : adaptor_{points},
          index_(
              std::make_unique<Index>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {
        index_->buildIndex();
    }

    // Up to k nearest neighbours: indices and squared distances, nearest first; returns count.
    std::size_t knn(const Eigen::Vector3d& q, std::size_t k, std::size_t* indices,
                    double* squared_distances) const {
        if (adaptor_.points.empty()) return 0;
        return index_->knnSearch(q.data(), k, indices, squared_distances);
    }
    // The nearest point (index, squared distance); false for an empty tree.
    bool nearest(const Eigen::Vector3d& q, std::size_t& index, double& squared_distance) const {
        return knn(q, 1, &index, &squared_distance) == 1;
    }
    // Any nanoflann result set (e.g. one that only counts neighbours within a radius).
    template <class ResultSet>
    void search(const Eigen::Vector3d& q, ResultSet& result) const {
        if (adaptor_.points.empty()) return;
        index_->findNeighbors(result, q.data(), nanoflann::SearchParams(32, 0.0F, false));
    }
    std::size_t size() const { return adaptor_.points.size(); }

private:
    struct Adaptor {
        const std::vector<Eigen::Vector3d>& points;
        std::size_t kdtree_get_point_count() const { return points.size(); }
        double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
        template <class BBox>
        bool kdtree_get_bbox(BBox&) const {
            return false;
        }
    };
    using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                      Adaptor, 3, std::size_t>;
    Adaptor adaptor_;
    std::unique_ptr<Index> index_;
};

}  // namespace lidarmesh
