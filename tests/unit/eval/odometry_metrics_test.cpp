// The KITTI devkit metric, ATE and RPE on trajectories whose errors follow by hand.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "eval/odometry_metrics.hpp"

using namespace lidarmesh;

namespace {

SE3 yaw(double angle, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
    return SE3(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(), t);
}

// Poses chained from one relative motion per frame: pose[i] = pose[i-1] * step(i).
template <class Step>
Trajectory chain(std::size_t frames, Step step) {
    Trajectory t;
    t.poses.push_back(SE3::identity());
    for (std::size_t i = 1; i < frames; ++i) t.poses.push_back(t.poses.back() * step(i));
    return t;
}

// A straight drive along x with 1 m per frame: frame i is at distance i.
Trajectory straight(std::size_t frames) {
    return chain(frames, [](std::size_t) { return SE3(Eigen::Matrix3d::Identity(), {1, 0, 0}); });
}

// A winding 3-D drive (yaw, pitch and height change), 1.5 m per frame.
Trajectory winding(std::size_t frames) {
    return chain(frames, [](std::size_t i) {
        const double a = 0.02 * std::sin(0.01 * static_cast<double>(i));
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.3 * a, Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
        return SE3(R, {1.5, 0.0, 0.05 * std::cos(0.03 * static_cast<double>(i))});
    });
}

// Segments of a 1 m/frame straight drive of `frames` frames: starts every 10 frames, and each
// segment of length L ends at frame first + L + 1 (frame first + L is at exactly L, not beyond).
std::size_t straightSegments(std::size_t frames, double length) {
    std::size_t n = 0;
    for (std::size_t first = 0; first < frames; first += 10) {
        if (first + static_cast<std::size_t>(length) + 1 < frames) ++n;
    }
    return n;
}

}  // namespace

TEST_CASE("A trajectory equal to the ground truth scores 0", "[eval][odometry]") {
    const Trajectory gt = winding(1200);
    const OdometryErrors e = evaluateOdometry(gt, gt);
    CHECK(e.segments > 0);
    CHECK(e.kitti_t_err == Approx(0.0).margin(1e-9));
    CHECK(e.kitti_r_err == Approx(0.0).margin(1e-4));  // acos near 1: ~1e-8 rad
    CHECK(e.ate_rmse == Approx(0.0).margin(1e-9));
    CHECK(e.rpe_t_mean == Approx(0.0).margin(1e-12));
    CHECK(e.rpe_r_max == Approx(0.0).margin(1e-5));
    CHECK(e.path_length == Approx(1199 * 1.5).epsilon(1e-3));
}

TEST_CASE("Every step 1 % too long gives t_err (L+1)/L % per segment, no rotation error",
          "[eval][odometry]") {
    const std::size_t frames = 1001;  // 1000 m
    const Trajectory gt = straight(frames);
    const Trajectory est = chain(frames, [](std::size_t) {
        return SE3(Eigen::Matrix3d::Identity(), {1.01, 0, 0});
    });
    const auto segments = kittiSegmentErrors(est, gt);
    double expected_sum = 0.0;
    std::size_t expected_count = 0;
    for (const double L : kKittiLengths) {
        expected_count += straightSegments(frames, L);
        expected_sum += static_cast<double>(straightSegments(frames, L)) * (L + 1) / L;
    }
    REQUIRE(segments.size() == expected_count);
    for (const auto& s : segments) {
        // The segment spans L + 1 m of ground truth; the estimate drives 1.01 (L + 1) m.
        CHECK(s.last == s.first + static_cast<std::size_t>(s.length) + 1);
        CHECK(s.t_err == Approx(0.01 * (s.length + 1) / s.length).epsilon(1e-9));
        CHECK(s.r_err == Approx(0.0).margin(1e-12));
    }
    const OdometryErrors e = evaluateOdometry(est, gt);
    CHECK(e.segments == expected_count);
    CHECK(e.kitti_t_err ==
          Approx(expected_sum / static_cast<double>(expected_count)).epsilon(1e-9));
    CHECK(e.kitti_r_err == Approx(0.0).margin(1e-9));
    REQUIRE(e.per_length.size() == 8);
    for (const auto& l : e.per_length) {
        CHECK(l.errors.segments == straightSegments(frames, l.length));
        CHECK(l.errors.t_err == Approx(100.0 * 0.01 * (l.length + 1) / l.length).epsilon(1e-9));
    }
    // Per frame: 1 cm too far each step.
    CHECK(e.rpe_t_mean == Approx(0.01).epsilon(1e-9));
    CHECK(e.rpe_t_max == Approx(0.01).epsilon(1e-9));
    CHECK(e.rpe_t_rmse == Approx(0.01).epsilon(1e-9));
}

TEST_CASE("A constant yaw-rate error gives r_err = rate (L+1)/L", "[eval][odometry]") {
    const std::size_t frames = 1001;
    const double rate = 1e-3;  // rad per frame (per metre on this drive)
    const Trajectory gt = straight(frames);
    const Trajectory est = chain(frames, [&](std::size_t) { return yaw(rate, {1, 0, 0}); });
    const auto segments = kittiSegmentErrors(est, gt);
    REQUIRE(!segments.empty());
    for (const auto& s : segments) {
        CHECK(s.r_err == Approx(rate * (s.length + 1) / s.length).epsilon(1e-6));
    }
    const OdometryErrors e = evaluateOdometry(est, gt);
    for (const auto& l : e.per_length) {
        // rad/m -> deg per 100 m
        CHECK(l.errors.r_err ==
              Approx(rate * (l.length + 1) / l.length * 180.0 / M_PI * 100.0).epsilon(1e-6));
    }
    CHECK(e.rpe_r_mean == Approx(rate * 180.0 / M_PI).epsilon(1e-6));
}

TEST_CASE("A segment ends at the first frame strictly beyond start + L", "[eval][odometry]") {
    // 10 m per frame: frame 10 is at exactly 100 m, so the 100 m segment from frame 0 ends at 11.
    const Trajectory gt = chain(15, [](std::size_t) {
        return SE3(Eigen::Matrix3d::Identity(), {10, 0, 0});
    });
    auto segments = kittiSegmentErrors(gt, gt);
    REQUIRE(segments.size() == 1);  // from frame 0, L = 100 (frame 10 starts too late)
    CHECK(segments[0].first == 0);
    CHECK(segments[0].last == 11);
    CHECK(segments[0].length == 100.0);

    // A millimetre more in the first step puts frame 10 beyond 100 m.
    Trajectory longer = gt;
    const SE3 nudge(Eigen::Matrix3d::Identity(), {0.001, 0, 0});
    for (std::size_t i = 1; i < longer.size(); ++i) longer.poses[i] = nudge * longer.poses[i];
    segments = kittiSegmentErrors(longer, longer);
    REQUIRE(!segments.empty());
    CHECK(segments[0].last == 10);

    // A path of exactly 100 m has no segment: nothing lies beyond it.
    const Trajectory exact = chain(11, [](std::size_t) {
        return SE3(Eigen::Matrix3d::Identity(), {10, 0, 0});
    });
    CHECK(kittiSegmentErrors(exact, exact).empty());
    const OdometryErrors e = evaluateOdometry(exact, exact);
    CHECK(e.segments == 0);
    CHECK(e.per_length.empty());
}

TEST_CASE("ATE: a rigidly moved copy scores 0, a scaled square sqrt(2)", "[eval][odometry]") {
    const Trajectory gt = winding(300);
    const SE3 T(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                {100, -50, 3});
    Trajectory moved;
    for (const auto& p : gt.poses) moved.poses.push_back(T * p);
    CHECK(ateRmse(moved, gt) == Approx(0.0).margin(1e-8));
    // Relative motions are unchanged too, so the KITTI errors are 0.
    const OdometryErrors e = evaluateOdometry(moved, gt);
    CHECK(e.kitti_t_err == Approx(0.0).margin(1e-9));
    CHECK(e.ate_rmse == Approx(0.0).margin(1e-8));

    // The corners (+-1, +-1, 0) against the same corners doubled: the best rigid alignment is
    // the identity, every corner is sqrt(2) away.
    Trajectory square, doubled;
    for (const auto& c : {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(-1, 1, 0),
                          Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, -1, 0)}) {
        square.poses.emplace_back(Eigen::Matrix3d::Identity(), c);
        doubled.poses.emplace_back(Eigen::Matrix3d::Identity(), 2.0 * c);
    }
    CHECK(ateRmse(doubled, square) == Approx(std::sqrt(2.0)).epsilon(1e-9));
}

TEST_CASE("RPE per frame on a three-frame example", "[eval][odometry]") {
    // Ground truth: 1 m steps along x. Estimate: first step 1.1 m, second step turns by 0.1 rad
    // on the spot of a 1 m step.
    Trajectory gt, est;
    for (int i = 0; i < 3; ++i)
        gt.poses.emplace_back(Eigen::Matrix3d::Identity(), Eigen::Vector3d(i, 0, 0));
    est.poses.push_back(SE3::identity());
    est.poses.emplace_back(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1.1, 0, 0));
    est.poses.push_back(yaw(0.1, {2.1, 0, 0}));
    const OdometryErrors e = evaluateOdometry(est, gt);
    // Step 1: E = (I, 0.1 x); step 2: E = (Rz(0.1), 0).
    const double deg = 0.1 * 180.0 / M_PI;
    CHECK(e.rpe_t_mean == Approx(0.05).epsilon(1e-9));
    CHECK(e.rpe_t_max == Approx(0.1).epsilon(1e-9));
    CHECK(e.rpe_t_rmse == Approx(std::sqrt(0.01 / 2)).epsilon(1e-9));
    CHECK(e.rpe_r_mean == Approx(deg / 2).epsilon(1e-9));
    CHECK(e.rpe_r_max == Approx(deg).epsilon(1e-9));
    CHECK(e.rpe_r_rmse == Approx(deg / std::sqrt(2.0)).epsilon(1e-9));
    CHECK(e.segments == 0);
    CHECK(e.path_length == Approx(2.0));
}

TEST_CASE("Pooled KITTI errors are the mean over all segments, not of sequence means",
          "[eval][odometry]") {
    const Trajectory long_gt = straight(1001), short_gt = straight(301);
    const Trajectory long_est = chain(1001, [](std::size_t) {
        return SE3(Eigen::Matrix3d::Identity(), {1.01, 0, 0});
    });
    const PooledOdometryErrors p =
        evaluateOdometryPooled({long_est, short_gt}, {long_gt, short_gt});
    REQUIRE(p.per_sequence.size() == 2);
    const OdometryErrors& a = p.per_sequence[0];
    const OdometryErrors& b = p.per_sequence[1];
    CHECK(b.kitti_t_err == Approx(0.0).margin(1e-9));
    CHECK(p.kitti.segments == a.segments + b.segments);
    const double pooled = a.kitti_t_err * static_cast<double>(a.segments) /
                          static_cast<double>(a.segments + b.segments);
    CHECK(p.kitti.t_err == Approx(pooled).epsilon(1e-9));
    // 440 segments at ~1.3 % and 30 at 0: far from the mean of the two sequence means.
    CHECK(std::abs(p.kitti.t_err - 0.5 * (a.kitti_t_err + b.kitti_t_err)) > 0.3 * a.kitti_t_err);
    // The 300 m drive has segments of 100 and 200 m only; per length the pool mixes both.
    REQUIRE(p.per_length.size() == 8);
    CHECK(p.per_length[0].errors.segments ==
          straightSegments(1001, 100) + straightSegments(301, 100));
    CHECK(p.per_length[7].errors.t_err == Approx(100.0 * 0.01 * 801.0 / 800.0).epsilon(1e-9));
    CHECK_THROWS_AS(evaluateOdometryPooled({long_est}, {}), DataError);
}

TEST_CASE("Trajectories of different lengths are a data error", "[eval][odometry]") {
    CHECK_THROWS_AS(evaluateOdometry(straight(5), straight(6)), DataError);
}
