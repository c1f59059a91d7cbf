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

constexpr std::size_t kStep = 10;  // the devkit's step_size
constexpr double kDegrees = 180.0 / M_PI;

// E = (G_a^-1 G_b)^-1 (P_a^-1 P_b): the error of the estimated motion from frame a to b.
SE3 relativeError(const Trajectory& estimate, const Trajectory& truth, std::size_t a,
                  std::size_t b) {
    const SE3 gt = truth.poses[a].inverse() * truth.poses[b];
    const SE3 est = estimate.poses[a].inverse() * estimate.poses[b];
    return gt.inverse() * est;
}

}  // namespace

std::vector<KittiSegmentError> kittiSegmentErrors(const Trajectory& estimate,
                                                  const Trajectory& truth) {
    checkSizes(estimate, truth);
    const std::vector<double> dist = truth.distances();
    std::vector<KittiSegmentError> errors;
    for (std::size_t first = 0; first < truth.size(); first += kStep) {
        for (const double len : kKittiLengths) {
            // The first frame whose distance exceeds dist[first] + len strictly (upper_bound on
            // the non-decreasing distances); the devkit's lastFrameFromSegmentLength.
            const auto it = std::upper_bound(dist.begin() + static_cast<std::ptrdiff_t>(first),
                                             dist.end(), dist[first] + len);
            if (it == dist.end()) continue;
            const auto last = static_cast<std::size_t>(it - dist.begin());
            const SE3 e = relativeError(estimate, truth, first, last);
            errors.push_back({first, last, len, e.translation().norm() / len, e.angle() / len});
        }
    }
    return errors;
}

KittiErrors meanKittiErrors(const std::vector<KittiSegmentError>& segments) {
    KittiErrors out;
    out.segments = segments.size();
    if (segments.empty()) return out;
    for (const auto& s : segments) {
        out.t_err += s.t_err;
        out.r_err += s.r_err;
    }
    const auto n = static_cast<double>(segments.size());
    out.t_err *= 100.0 / n;             // fraction -> percent
    out.r_err *= 100.0 * kDegrees / n;  // rad/m -> deg per 100 m
    return out;
}

std::vector<KittiLengthErrors> kittiErrorsPerLength(
    const std::vector<KittiSegmentError>& segments) {
    std::vector<KittiLengthErrors> out;
    for (const double len : kKittiLengths) {
        std::vector<KittiSegmentError> of_length;
        for (const auto& s : segments) {
            if (s.length == len) of_length.push_back(s);
        }
        if (!of_length.empty()) out.push_back({len, meanKittiErrors(of_length)});
    }
    return out;
}

double ateRmse(const Trajectory& estimate, const Trajectory& truth) {
    checkSizes(estimate, truth);
    if (estimate.empty()) return 0.0;
    Eigen::Matrix3Xd src(3, estimate.size()), dst(3, truth.size());
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        src.col(static_cast<Eigen::Index>(i)) = estimate.poses[i].translation();
        dst.col(static_cast<Eigen::Index>(i)) = truth.poses[i].translation();
    }
    // Fewer than 3 positions do not determine a rotation; they are compared as they are.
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
    const KittiErrors kitti = meanKittiErrors(segments);
    out.segments = kitti.segments;
    out.kitti_t_err = kitti.t_err;
    out.kitti_r_err = kitti.r_err;
    out.per_length = kittiErrorsPerLength(segments);
    out.ate_rmse = ateRmse(estimate, truth);
    double t_squares = 0.0, r_squares = 0.0;
    for (std::size_t i = 1; i < truth.size(); ++i) {
        const SE3 e = relativeError(estimate, truth, i - 1, i);
        const double t = e.translation().norm();
        const double r = e.angle() * kDegrees;
        out.rpe_t_mean += t;
        out.rpe_r_mean += r;
        t_squares += t * t;
        r_squares += r * r;
        out.rpe_t_max = std::max(out.rpe_t_max, t);
        out.rpe_r_max = std::max(out.rpe_r_max, r);
    }
    if (truth.size() > 1) {
        const auto n = static_cast<double>(truth.size() - 1);
        out.rpe_t_mean /= n;
        out.rpe_r_mean /= n;
        out.rpe_t_rmse = std::sqrt(t_squares / n);
        out.rpe_r_rmse = std::sqrt(r_squares / n);
    }
    const auto d = truth.distances();
    out.path_length = d.empty() ? 0.0 : d.back();
    return out;
}

PooledOdometryErrors evaluateOdometryPooled(const std::vector<Trajectory>& estimates,
                                            const std::vector<Trajectory>& truths) {
    if (estimates.size() != truths.size()) {
        throw DataError(std::to_string(estimates.size()) + " estimated trajectories but " +
                        std::to_string(truths.size()) + " ground-truth trajectories");
    }
    PooledOdometryErrors out;
    std::vector<KittiSegmentError> pooled;
    for (std::size_t i = 0; i < estimates.size(); ++i) {
        const auto segments = kittiSegmentErrors(estimates[i], truths[i]);
        pooled.insert(pooled.end(), segments.begin(), segments.end());
        out.per_sequence.push_back(evaluateOdometry(estimates[i], truths[i]));
    }
    out.kitti = meanKittiErrors(pooled);
    out.per_length = kittiErrorsPerLength(pooled);
    return out;
}

}  // namespace lidarmesh
