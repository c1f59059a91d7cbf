#pragma once
// Odometry accuracy as the field measures it.
// - KITTI (the devkit's evaluate_odometry.cpp): for every 10th start frame s and every length
//   L in {100, ..., 800} m, the end e is the first frame whose ground-truth path distance
//   exceeds dist(s) + L strictly (no segment if there is none); E = (G_s^-1 G_e)^-1 (P_s^-1 P_e);
//   the segment's errors are ||t_E|| / L and acos(clamp((tr(R_E) - 1) / 2)) / L. The score is
//   the plain mean over all segments, pooled over all sequences (not a mean of per-sequence
//   means): t_err in %, r_err in deg per 100 m. The devkit's E is the inverse of this one,
//   which has the same rotation angle and the same translation norm.
// - ATE: RMSE of positions after the Umeyama (1991) rigid alignment (no scale) of the
//   estimate to the truth.
// - RPE: per-frame relative pose error (consecutive frames), for short sequences where no
//   KITTI segment fits.

#include <cstddef>
#include <vector>

#include "core/trajectory.hpp"

namespace lidarmesh {

// The segment lengths of the KITTI devkit, metres.
inline constexpr double kKittiLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};

struct KittiSegmentError {
    std::size_t first = 0;  // start frame
    std::size_t last = 0;   // end frame: the first beyond dist(first) + length
    double length = 0.0;    // metres
    double t_err = 0.0;     // fraction of the length
    double r_err = 0.0;     // radians per metre
};

// Plain means over a set of segments.
struct KittiErrors {
    std::size_t segments = 0;
    double t_err = 0.0;  // percent
    double r_err = 0.0;  // degrees per 100 m
};

struct KittiLengthErrors {
    double length = 0.0;  // metres
    KittiErrors errors;   // over the segments of this length
};

struct OdometryErrors {
    std::size_t segments = 0;                   // KITTI segments that fit in the sequence
    double kitti_t_err = 0.0;                   // percent
    double kitti_r_err = 0.0;                   // degrees per 100 m
    std::vector<KittiLengthErrors> per_length;  // the lengths with at least one segment
    double ate_rmse = 0.0;                      // metres
    double rpe_t_mean = 0.0;                    // metres per frame
    double rpe_r_mean = 0.0;                    // degrees per frame
    double rpe_t_rmse = 0.0;
    double rpe_r_rmse = 0.0;
    double rpe_t_max = 0.0;
    double rpe_r_max = 0.0;
    double path_length = 0.0;  // metres of ground truth
};

// Every function throws DataError if the estimate and the truth differ in length.
std::vector<KittiSegmentError> kittiSegmentErrors(const Trajectory& estimate,
                                                  const Trajectory& truth);
// The plain mean of t_err and r_err over the given segments (all zero for none).
KittiErrors meanKittiErrors(const std::vector<KittiSegmentError>& segments);
// The same, per length, for the lengths that have segments, in increasing length.
std::vector<KittiLengthErrors> kittiErrorsPerLength(const std::vector<KittiSegmentError>& segments);

double ateRmse(const Trajectory& estimate, const Trajectory& truth);
OdometryErrors evaluateOdometry(const Trajectory& estimate, const Trajectory& truth);

// Several sequences scored as one (the KITTI benchmark's number): the segments of all
// sequences pooled, KITTI errors overall and per length, per_sequence in the given order.
struct PooledOdometryErrors {
    KittiErrors kitti;
    std::vector<KittiLengthErrors> per_length;
    std::vector<OdometryErrors> per_sequence;
};
// estimates[i] is scored against truths[i]; DataError if the counts differ.
PooledOdometryErrors evaluateOdometryPooled(const std::vector<Trajectory>& estimates,
                                            const std::vector<Trajectory>& truths);

}  // namespace lidarmesh
