#include "loop_closure/icp_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "association/point_map_association.hpp"
#include "core/scan_filters.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernels/robust_kernels.hpp"
#include "registration/metrics/point_to_plane.hpp"

namespace lidarmesh {

Eigen::Matrix3d tiltOf(const Eigen::Matrix3d& R) {
    const double heading = std::atan2(R(1, 0), R(0, 0));
    return Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
}

namespace {

// The coarse scans of keyframes [first, last] in the frame of keyframe `frame`, merged and
// voxel-downsampled once more where they overlap.
std::shared_ptr<PointCloud> neighbourhood(const std::vector<Keyframe>& keyframes, std::size_t first,
                                          std::size_t last, std::size_t frame, double voxel) {
    Scan merged;
    const SE3 to_frame = keyframes[frame].pose.inverse();
    for (std::size_t k = first; k <= last; ++k) {
        const SE3 T = to_frame * keyframes[k].pose;
        const Keyframe& kf = keyframes[k];
        for (std::size_t i = 0; i < kf.coarse_points.size(); ++i) {
            merged.points.push_back(T * kf.coarse_points[i]);
            merged.normals.push_back(T.rotation() * kf.coarse_normals[i]);
        }
    }
    const Scan down = voxelDownsample(merged, voxel);
    auto cloud = std::make_shared<PointCloud>();
    cloud->points = down.points;
    cloud->normals = down.normals;
    return cloud;
}

}  // namespace

LoopVerification IcpVerifier::verify(const std::vector<Keyframe>& keyframes,
                                     const LoopCandidate& loop) const {
    LoopVerification out;
    const Keyframe& q = keyframes[loop.query];
    const Keyframe& c = keyframes[loop.candidate];
    const std::size_t n = static_cast<std::size_t>(config_.neighbours);
    const std::size_t first = loop.candidate >= n ? loop.candidate - n : 0;
    // Only keyframes older than the query: the neighbourhood is the earlier visit.
    const std::size_t last = std::min(loop.candidate + n, loop.query - 1);
    // The odometry's word first: a candidate the graph puts farther away than any drift
    // allows (plus the first registration's reach) is an aliased place, not worth registering.
    const SE3 estimate = c.pose.inverse() * q.pose;
    const double allowed =
        config_.max_offset + config_.max_offset_per_metre * std::abs(q.travelled - c.travelled);
    if (estimate.translation().norm() > allowed + config_.max_distance) {
        out.offset = estimate.translation().norm();
        out.reason = "offset";
        return out;
    }
    const std::shared_ptr<PointCloud> target =
        neighbourhood(keyframes, first, last, c.id, config_.voxel);

    // The yaw prior between the two levelled frames (scan_context.hpp), no translation.
    const Eigen::Matrix3d R0 =
        tiltOf(c.pose.rotation()).transpose() *
        Eigen::AngleAxisd(loop.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        tiltOf(q.pose.rotation());
    SE3 pose(R0, Eigen::Vector3d::Zero());

    PointMapAssociation::Config gate;
    gate.max_distance = config_.max_distance;
    PointMapAssociation association(gate);
    association.setTarget(RegistrationTarget::ofPoints(target, 1));
    const PointToPlane metric{PointToPlane::Config{}};
    KernelScaleConfig huber;
    huber.scale = 0.5;
    const HuberKernel kernel(huber);
    SolverConfig solver;
    solver.max_iterations = config_.max_iterations;
    solver.convergence = 1e-4;
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    // Wide, then within the inlier distance (a scale near the inliers' residuals).
    RegistrationResult r = registerScan(q.coarse_points, q.coarse_normals, origin, pose,
                                        {association, metric, kernel}, solver);
    out.iterations = r.iterations;
    association.setMaxDistance(config_.inlier_distance);
    huber.scale = config_.inlier_distance;
    const HuberKernel narrow(huber);
    r = registerScan(q.coarse_points, q.coarse_normals, origin, r.pose,
                     {association, metric, narrow}, solver);
    out.iterations += r.iterations;
    out.relative = r.pose;

    // Inliers: query points within inlier_distance of the neighbourhood under the result.
    std::vector<Eigen::Vector3d> world(q.coarse_points.size());
    for (std::size_t i = 0; i < world.size(); ++i) world[i] = r.pose * q.coarse_points[i];
    Correspondences pairs;
    association.associate(world, r.pose * origin, pairs);
    double sum = 0.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Eigen::Vector3d d =
            world[static_cast<std::size_t>(pairs.source[k])] - pairs.target[k];
        const double e = pairs.normal[k].squaredNorm() > 0.0 ? pairs.normal[k].dot(d) : d.norm();
        sum += e * e;
    }
    out.inlier_ratio =
        world.empty() ? 0.0 : static_cast<double>(pairs.size()) / static_cast<double>(world.size());
    out.rmse = pairs.size() > 0 ? std::sqrt(sum / static_cast<double>(pairs.size())) : 0.0;
    out.offset = (estimate.translation() - out.relative.translation()).norm();

    if (r.correspondences < 6 || pairs.size() < 6) {
        out.reason = "registration";
    } else if (out.inlier_ratio < config_.min_inlier_ratio) {
        out.reason = "inliers";
    } else if (out.rmse > config_.max_rmse) {
        out.reason = "residual";
    } else if (out.offset > allowed) {
        out.reason = "offset";
    } else {
        out.accepted = true;
        out.reason = "accepted";
    }
    return out;
}

}  // namespace lidarmesh
