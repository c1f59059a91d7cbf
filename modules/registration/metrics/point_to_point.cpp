#include "registration/metrics/point_to_point.hpp"

#include "registration/metrics/accumulate.hpp"

namespace lidarmesh {

LinearSystem PointToPoint::linearize(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<Eigen::Vector3d>&,
                                     const Correspondences& pairs, const Kernel& kernel) const {
    std::vector<double> residuals(pairs.size()), weights;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        residuals[i] = (points[pairs.source[i]] - pairs.target[i]).norm();
    }
    kernel.weights(residuals, weights);
    return accumulate<3>(pairs.size(), weights, [&](std::size_t i, auto& J, auto& r) {
        const Eigen::Vector3d& p = points[pairs.source[i]];
        J = pointJacobian(p);
        r = p - pairs.target[i];
    });
}

}  // namespace lidarmesh
