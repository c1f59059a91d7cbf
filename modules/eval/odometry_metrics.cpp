#include "eval/odometry_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/error.hpp"

namespace lidarmesh {

namespace {

void checkSizes(const Trajectory& estimate, const Trajectory& truth) {
    if (estimate.size() != truth.size()) {
        throw DataError("trajectory has " + std::to_string(estimate.size()) +
                        " poses but the ground truth has " + std::to_string(truth.size()));
    }
}

constexpr double kLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};
constexpr std::size_t kStep = 10;  // the devkit's step_size

}  // namespace

std::vector<KittiSegmentError> kittiSegmentErrors(const Trajectory& estimate,
                                                  const Trajectory& truth) {
    checkSizes(estimate, truth);
    const std::vector<double> dist = truth.distances();
    std::vector<KittiSegmentError> errors;
    for (std::size_t first = 0; first < truth.size(); first += kStep) {
        for (const double len : kLengths) {
            // The first frame whose distance exceeds dist[first] + len (strictly).
            const auto it = std::upper_bound(dist.begin() + first, dist.end(), dist[first] + len);
            if (it == dist.end()) continue;
            const auto last = static_cast<std::size_t>(it - dist.begin());
            const SE3 gt = truth.poses[first].inverse() * truth.poses[last];
            const SE3 est = estimate.poses[first].inverse() * estimate.poses[last];
            const SE3 e = gt.inverse() * est;
            errors.push_back({first, len, e.translation().norm() / len, e.angle() / len});
        }
    }
    return errors;
}

double ateRmse(const Trajectory& estimate, const Trajectory& truth) {
    checkSizes(estimate, truth);
    if (estimate.empty()) return 0.0;
    Eigen::Matrix3Xd src(3, estimate.size()), dst(3, truth.size());
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        src.col(static_cast<Eigen::Index>(i)) = estimate.poses[i].translation();
        dst.col(static_cast<Eigen::Index>(i)) = truth.poses[i].translation();
    }
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (estimate.size() >= 3) T = Eigen::umeyama(src, dst, false);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < src.cols(); ++i) {
        const Eigen::Vector3d p = T.topLeftCorner<3, 3>() * src.col(i) + T.topRightCorner<3, 1>();
        sum += (p - dst.col(i)).squaredNorm();
    }
    return std::sqrt(sum / static_cast<double>(src.cols()));
}

OdometryErrors evaluateOdometry(const Trajectory& estimate, const Trajectory& truth) {
    checkSizes(estimate, truth);
    OdometryErrors out;
    const auto segments = kittiSegmentErrors(estimate, truth);
    out.segments = segments.size();
    for (const auto& s : segments) {
        out.kitti_t_err += s.t_err;
        out.kitti_r_err += s.r_err;
    }
    if (!segments.empty()) {
        out.kitti_t_err *= 100.0 / static_cast<double>(segments.size());
        out.kitti_r_err *= 100.0 * 180.0 / M_PI / static_cast<double>(segments.size());
    }
    out.ate_rmse = ateRmse(estimate, truth);
    for (std::size_t i = 1; i < truth.size(); ++i) {
        const SE3 gt = truth.poses[i - 1].inverse() * truth.poses[i];
        const SE3 est = estimate.poses[i - 1].inverse() * estimate.poses[i];
        const SE3 e = gt.inverse() * est;
        const double t = e.translation().norm();
        const double r = e.angle() * 180.0 / M_PI;
        out.rpe_t_mean += t;
        out.rpe_r_mean += r;
        out.rpe_t_max = std::max(out.rpe_t_max, t);
        out.rpe_r_max = std::max(out.rpe_r_max, r);
    }
    if (truth.size() > 1) {
        out.rpe_t_mean /= static_cast<double>(truth.size() - 1);
        out.rpe_r_mean /= static_cast<double>(truth.size() - 1);
    }
    const auto d = truth.distances();
    out.path_length = d.empty() ? 0.0 : d.back();
    return out;
}

}  // namespace lidarmesh
