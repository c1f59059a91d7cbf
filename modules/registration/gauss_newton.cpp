#include "registration/gauss_newton.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <Eigen/Cholesky>

namespace lidarmesh {

namespace {

// Poses kept to recognise a limit cycle: near the optimum the association can flip a few
// pairs of tens of thousands back and forth (a ray that hits one triangle, then its neighbour),
// so the estimate cycles through two to five poses some 10-700 um apart, each step above
// the convergence bound, until the cap (lidarmesh run --icp-trace: PUMA on the real street
// clip, 12 of 21 frames). Coming back to within the bound of a pose of the last kCycle
// iterations is then no change over the cycle: the solver has converged
// (SolverConfig::stop_on_cycle).
constexpr int kCycle = 8;

}  // namespace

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
    std::array<SE3, kCycle> recent;  // the poses before the last update, newest at it % kCycle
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
        recent[it % kCycle] = result.pose;
        const int kept = std::min(it + 1, kCycle);  // poses in `recent`
        result.pose = SE3::exp(dx) * result.pose;
        bool settled = dx.norm() < config.convergence;
        // The newest kept pose is the one just left (that is dx itself); the others are
        // the cycle's earlier poses.
        for (int lag = 2; config.stop_on_cycle && lag <= kept && !settled; ++lag) {
            const SE3& before = recent[(it - lag + 1 + kCycle) % kCycle];
            settled = (before.inverse() * result.pose).log().norm() < config.convergence;
        }
        if (settled && kernel == &stages.kernel) {
            result.converged = true;
            break;
        }
        widen = std::max(1.0, 0.5 * widen);
    }
    return result;
}

}  // namespace lidarmesh
