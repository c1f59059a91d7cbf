#pragma once
// Stage `metric`: the ICP error between paired points, linearised for Gauss-Newton on SE(3).
// The pose is perturbed on the left, T <- exp(dx) T with dx = (rho, phi), so the Jacobian of a
// world point p = T x is d(exp(dx) p)/d(dx) = [I, -hat(p)].

#include <cstddef>
#include <vector>

#include "association/correspondences.hpp"
#include "core/registry.hpp"
#include "core/se3.hpp"
#include "registration/kernel.hpp"

namespace lidarmesh {

// The normal equations H dx = -b of one Gauss-Newton step.
struct LinearSystem {
    Matrix6d H = Matrix6d::Zero();
    Vector6d b = Vector6d::Zero();
    double cost = 0.0;  // sum of weighted squared residuals
    LinearSystem& operator+=(const LinearSystem& o) {
        H += o.H;
        b += o.b;
        cost += o.cost;
        return *this;
    }
};

class Metric {
public:
    virtual ~Metric() = default;
    virtual bool needsTargetNormals() const = 0;
    virtual bool needsSourceNormals() const { return false; }
    // `points` and `normals` are the source in the world frame under the current estimate
    // (`normals` empty unless needsSourceNormals()).
    virtual LinearSystem linearize(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector3d>& normals,
                                   const Correspondences& pairs, const Kernel& kernel) const = 0;
};

Registry<Metric>& metricRegistry();

}  // namespace lidarmesh
