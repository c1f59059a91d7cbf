#pragma once
// Shared by the metrics: robust weights for a batch of residual magnitudes, then a parallel
// sum of the weighted normal equations. The sum is deterministic (fixed split and join order),
// so a run gives the same poses, and so the same meshes, every time.

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "registration/metric.hpp"

namespace lidarmesh {

// residual(i, J, r) fills the Jacobian J (Rows x 6) and residual r (Rows) of pair i.
template <int Rows, class Residual>
LinearSystem accumulate(std::size_t n, const std::vector<double>& weights, Residual&& residual) {
    using Jac = Eigen::Matrix<double, Rows, 6>;
    using Res = Eigen::Matrix<double, Rows, 1>;
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, n, 1024), LinearSystem{},
        [&](const tbb::blocked_range<std::size_t>& range, LinearSystem sum) {
            Jac J;
            Res r;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                residual(i, J, r);
                const double w = weights[i];
                sum.H.noalias() += w * J.transpose() * J;
                sum.b.noalias() += w * J.transpose() * r;
                sum.cost += w * r.squaredNorm();
            }
            return sum;
        },
        [](LinearSystem a, const LinearSystem& b) { return a += b; });
}

// [I, -hat(p)]: the Jacobian of a world point under a left perturbation of the pose.
inline Eigen::Matrix<double, 3, 6> pointJacobian(const Eigen::Vector3d& p) {
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -hat(p);
    return J;
}

}  // namespace lidarmesh
