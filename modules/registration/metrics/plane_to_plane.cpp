#include "registration/metrics/plane_to_plane.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "registration/metrics/accumulate.hpp"

namespace lidarmesh {

namespace {
Eigen::Matrix3d discCovariance(const Eigen::Vector3d& n, double eps) {
    if (n.squaredNorm() < 0.5) return Eigen::Matrix3d::Identity();  // no normal: isotropic
    const Eigen::Matrix3d nn = n * n.transpose();
    return eps * nn + (Eigen::Matrix3d::Identity() - nn);
}
}  // namespace

LinearSystem PlaneToPlane::linearize(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<Eigen::Vector3d>& normals,
                                     const Correspondences& pairs, const Kernel& kernel) const {
    const std::size_t n = pairs.size();
    // Whitening L^T with L L^T = (C_q + C_p)^-1, so that the residual is L^T e.
    std::vector<Eigen::Matrix3d> whiten(n);
    std::vector<double> residuals(n), weights;
    const double eps = config_.epsilon;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d source_normal =
            normals.empty() ? Eigen::Vector3d::Zero() : normals[pairs.source[i]];
        const Eigen::Matrix3d C =
            discCovariance(pairs.normal[i], eps) + discCovariance(source_normal, eps);
        const Eigen::Matrix3d info = C.inverse();
        whiten[i] = Eigen::LLT<Eigen::Matrix3d>(info).matrixL().transpose();
        // The kernel sees the Mahalanobis distance scaled back to metres of plane distance:
        // for aligned discs, 2 eps e^T info e -> (n . e)^2.
        const Eigen::Vector3d e = points[pairs.source[i]] - pairs.target[i];
        residuals[i] = std::sqrt(2.0 * eps * e.dot(info * e));
    }
    kernel.weights(residuals, weights);
    // Scale the weights so that the cost is in the same units as point-to-plane.
    for (auto& w : weights) w *= 2.0 * eps;
    return accumulate<3>(n, weights, [&](std::size_t i, auto& J, auto& r) {
        const Eigen::Vector3d& p = points[pairs.source[i]];
        J = whiten[i] * pointJacobian(p);
        r = whiten[i] * (p - pairs.target[i]);
    });
}

}  // namespace lidarmesh
