#pragma once
// Scan-to-target registration: Gauss-Newton on SE(3) with robust reweighting. Every iteration
// re-associates the FULL scan under the current estimate (the source never shrinks to the
// previous inliers, unlike the reference PUMA code).

#include <cstddef>
#include <vector>

#include "association/association.hpp"
#include "core/config.hpp"
#include "core/se3.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"
#include "registration/solver_trace.hpp"

namespace lidarmesh {

struct SolverConfig : Config<SolverConfig> {
    int max_iterations = 30;
    double convergence = 1e-5;  // stop when |dx| (m and rad) falls below
    // > 1: the kernel's scale at the first iteration, as a multiple of its own, halved each
    // iteration down to the kernel's (graduated non-convexity, Yang et al., RA-L 2020): a
    // narrow redescending kernel alone gives a pair a metre off almost no weight, so from a
    // poor prediction (a standing start, a turn's entry) it crawls; the solver converges
    // only once the kernel is its own.
    double kernel_start = 1.0;
    // Near the optimum the association can flip a few pairs back and forth (a ray that hits
    // one triangle, then its neighbour), so the estimate cycles through a few poses farther
    // apart than `convergence` until the cap. true: coming back to within `convergence` of
    // one of the last 8 poses is no change over the cycle, and the solver has converged.
    // false: only a step below `convergence` stops it (PUMA's reference code).
    bool stop_on_cycle = true;
    template <class V>
    void fields(V& v) {
        v("max_iterations", max_iterations, "Gauss-Newton iteration cap");
        v("convergence", convergence, "stop when the update norm falls below this");
        v("kernel_start", kernel_start,
          "the kernel's scale at the first iteration, times its own, halved each iteration "
          "(1: the kernel's own throughout)");
        v("stop_on_cycle", stop_on_cycle,
          "converged when the estimate returns to within `convergence` of one of its last 8 "
          "poses (a limit cycle of the association)");
    }
    void validate(const ConfigNode& node) const {
        require(max_iterations >= 1, node, "max_iterations", ">= 1", max_iterations);
        require(convergence > 0.0, node, "convergence", "> 0", convergence);
        require(kernel_start >= 1.0, node, "kernel_start", ">= 1", kernel_start);
    }
};

struct RegistrationResult {
    SE3 pose;
    int iterations = 0;
    std::size_t correspondences = 0;  // in the last iteration
    bool converged = false;
    double rmse = 0.0;  // of the weighted residuals in the last iteration
};

struct RegistrationStages {
    const Association& association;
    const Metric& metric;
    const Kernel& kernel;
};

// Aligns `points` (sensor frame, with `normals` when the metric needs them; `origin` the
// sensor centre in that frame) to the association's current target, starting at `initial`.
// With `trace`, each iteration's pairs, cost and step are appended to it.
RegistrationResult registerScan(const std::vector<Eigen::Vector3d>& points,
                                const std::vector<Eigen::Vector3d>& normals,
                                const Eigen::Vector3d& origin, const SE3& initial,
                                const RegistrationStages& stages, const SolverConfig& config,
                                SolverTrace* trace = nullptr);

}  // namespace lidarmesh
