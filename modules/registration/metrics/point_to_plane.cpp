#include "registration/metrics/point_to_plane.hpp"

#include <cmath>

#include "registration/metrics/accumulate.hpp"

namespace lidarmesh {

LinearSystem PointToPlane::linearize(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<Eigen::Vector3d>&,
                                     const Correspondences& pairs, const Kernel& kernel) const {
    std::vector<double> residuals(pairs.size()), weights;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        residuals[i] = std::abs(pairs.normal[i].dot(points[pairs.source[i]] - pairs.target[i]));
    }
    kernel.weights(residuals, weights);
    return accumulate<1>(pairs.size(), weights, [&](std::size_t i, auto& J, auto& r) {
        const Eigen::Vector3d& p = points[pairs.source[i]];
        const Eigen::Vector3d& n = pairs.normal[i];
        J = n.transpose() * pointJacobian(p);
        r(0) = n.dot(p - pairs.target[i]);
    });
}

}  // namespace lidarmesh
