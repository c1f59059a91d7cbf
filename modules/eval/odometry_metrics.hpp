#pragma once
// Odometry accuracy as the field measures it.
// - KITTI (the devkit's evaluate_odometry): for every 10th start frame and every length L in
//   {100, ..., 800} m, the end is the first frame whose ground-truth path distance exceeds
//   start + L; E = (G_s^-1 G_e)^-1 (P_s^-1 P_e); errors are |t_E| / L and angle(R_E) / L,
//   averaged over all segments: t_err in %, r_err in deg per 100 m.
// - ATE: RMSE of positions after the Umeyama (1991) rigid alignment of estimate to truth.
// - RPE: per-frame relative pose error, for short sequences where no KITTI segment fits.

#include <cstddef>
#include <vector>

#include "core/trajectory.hpp"

namespace lidarmesh {

struct KittiSegmentError {
    std::size_t first = 0;
    double length = 0.0;  // metres
    double t_err = 0.0;   // fraction of the length
    double r_err = 0.0;   // radians per metre
};

struct OdometryErrors {
    std::size_t segments = 0;  // KITTI segments that fit in the sequence
    double kitti_t_err = 0.0;  // percent
    double kitti_r_err = 0.0;  // degrees per 100 m
    double ate_rmse = 0.0;     // metres
    double rpe_t_mean = 0.0;   // metres per frame
    double rpe_r_mean = 0.0;   // degrees per frame
    double rpe_t_max = 0.0;
    double rpe_r_max = 0.0;
    double path_length = 0.0;  // metres of ground truth
};

// Throws DataError if the trajectories differ in length.
std::vector<KittiSegmentError> kittiSegmentErrors(const Trajectory& estimate,
                                                  const Trajectory& truth);
double ateRmse(const Trajectory& estimate, const Trajectory& truth);
OdometryErrors evaluateOdometry(const Trajectory& estimate, const Trajectory& truth);

}  // namespace lidarmesh
