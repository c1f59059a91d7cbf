#include "loop_closure/ceres_pose_graph.hpp"

#include <memory>
#include <vector>

#include <ceres/ceres.h>

namespace lidarmesh {

namespace {

// Ceres' examples/slam/pose_graph_3d/pose_graph_3d_error_term.h: the relative pose of b in a
// against the measurement, rotation error as twice the vector part of the quaternion error.
struct RelativePoseError {
    RelativePoseError(const SE3& measured, const Eigen::Matrix<double, 6, 1>& inverse_sigma)
        : p(measured.translation()), q(measured.rotation()), w(inverse_sigma) {}

    template <class T>
    bool operator()(const T* qa_, const T* pa_, const T* qb_, const T* pb_, T* r_) const {
        const Eigen::Map<const Eigen::Quaternion<T>> qa(qa_), qb(qb_);
        const Eigen::Map<const Eigen::Matrix<T, 3, 1>> pa(pa_), pb(pb_);
        const Eigen::Quaternion<T> qa_inv = qa.conjugate();
        const Eigen::Quaternion<T> q_ab = qa_inv * qb;
        const Eigen::Matrix<T, 3, 1> p_ab = qa_inv * (pb - pa);
        const Eigen::Quaternion<T> dq = q.template cast<T>() * q_ab.conjugate();
        Eigen::Map<Eigen::Matrix<T, 6, 1>> r(r_);
        r.template head<3>() = p_ab - p.template cast<T>();
        r.template tail<3>() = T(2.0) * dq.vec();
        for (int i = 0; i < 6; ++i) r(i) *= T(w(i));
        return true;
    }

    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    Eigen::Matrix<double, 6, 1> w;
};

}  // namespace

OptimizerReport CeresPoseGraph::optimize(PoseGraph& graph) const {
    OptimizerReport report;
    const std::size_t n = graph.nodes.size();
    if (n < 2) return report;
    std::vector<Eigen::Quaterniond> q(n);
    std::vector<Eigen::Vector3d> p(n);
    for (std::size_t i = 0; i < n; ++i) {
        q[i] = Eigen::Quaterniond(graph.nodes[i].rotation()).normalized();
        p[i] = graph.nodes[i].translation();
    }
    Eigen::Matrix<double, 6, 1> odometry_w, loop_w;
    odometry_w << Eigen::Vector3d::Constant(1.0 / config_.odometry_sigma_translation),
        Eigen::Vector3d::Constant(1.0 / config_.odometry_sigma_rotation);
    loop_w << Eigen::Vector3d::Constant(1.0 / config_.loop_sigma_translation),
        Eigen::Vector3d::Constant(1.0 / config_.loop_sigma_rotation);

    ceres::Problem problem;
    for (const PoseGraphEdge& e : graph.edges) {
        auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(
            new RelativePoseError(e.measured, e.loop ? loop_w : odometry_w));
        ceres::LossFunction* loss = nullptr;
        // The loss sees the squared, weighted residual: a scale in standard deviations.
        if (e.loop && config_.loop_loss == "cauchy")
            loss = new ceres::CauchyLoss(config_.loop_loss_scale);
        if (e.loop && config_.loop_loss == "huber")
            loss = new ceres::HuberLoss(config_.loop_loss_scale);
        problem.AddResidualBlock(cost, loss, q[e.from].coeffs().data(), p[e.from].data(),
                                 q[e.to].coeffs().data(), p[e.to].data());
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!problem.HasParameterBlock(q[i].coeffs().data())) continue;
        problem.SetManifold(q[i].coeffs().data(), new ceres::EigenQuaternionManifold);
    }
    if (problem.HasParameterBlock(q[0].coeffs().data())) {
        problem.SetParameterBlockConstant(q[0].coeffs().data());
        problem.SetParameterBlockConstant(p[0].data());
    }
    ceres::Solver::Options options;
    options.max_num_iterations = config_.max_iterations;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    report.iterations = static_cast<int>(summary.iterations.size());
    report.initial_cost = summary.initial_cost;
    report.final_cost = summary.final_cost;
    for (std::size_t i = 0; i < n; ++i) {
        graph.nodes[i] = SE3(q[i].normalized().toRotationMatrix(), p[i]);
    }
    return report;
}

}  // namespace lidarmesh
