#include "registration/gauss_newton.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Cholesky>

namespace lidarmesh {

RegistrationResult registerScan(const std::vector<Eigen::Vector3d>& points,
                                const std::vector<Eigen::Vector3d>& normals,
                                const Eigen::Vector3d& origin, const SE3& initial,
                                const RegistrationStages& stages, const SolverConfig& config,
                                SolverTrace* trace) {
    RegistrationResult result;
    result.pose = initial;
    const bool with_normals = stages.metric.needsSourceNormals() && !normals.empty();
    std::vector<Eigen::Vector3d> world(points.size());
    std::vector<Eigen::Vector3d> world_normals(with_normals ? normals.size() : 0);
    Correspondences pairs;
    double widen = config.kernel_start;  // the kernel's scale factor this iteration
    std::unique_ptr<Kernel> wide;
    for (int it = 0; it < config.max_iterations; ++it) {
        const SE3& T = result.pose;
        for (std::size_t i = 0; i < points.size(); ++i) world[i] = T * points[i];
        if (with_normals) {
            for (std::size_t i = 0; i < normals.size(); ++i) {
                world_normals[i] = T.rotation() * normals[i];
            }
        }
        stages.association.associate(world, T * origin, pairs);
        result.correspondences = pairs.size();
        result.iterations = it + 1;
        SolverIteration* row = trace ? &trace->begin(pairs, points.size()) : nullptr;
        if (pairs.size() < 6) break;  // not enough constraints for 6 DoF
        const Kernel* kernel = &stages.kernel;
        if (widen > 1.0 && (wide = stages.kernel.scaled(widen))) kernel = wide.get();
        const LinearSystem sys = stages.metric.linearize(world, world_normals, pairs, *kernel);
        result.rmse = std::sqrt(sys.cost / static_cast<double>(pairs.size()));
        const Vector6d dx = sys.H.ldlt().solve(-sys.b);
        if (row) {
            row->cost = sys.cost;
            row->rmse = result.rmse;
            row->step_m = dx.head<3>().norm();
            row->step_deg = dx.tail<3>().norm() * 180.0 / M_PI;
        }
        if (!dx.allFinite()) break;
        result.pose = SE3::exp(dx) * result.pose;
        if (dx.norm() < config.convergence && kernel == &stages.kernel) {
            result.converged = true;
            break;
        }
        widen = std::max(1.0, 0.5 * widen);
    }
    return result;
}

}  // namespace lidarmesh
