#pragma once
// Motion compensation of a spinning LiDAR's sweep (deskewing), as in KISS-ICP (Vizzo et al.
// 2023, Sec. III-A): under constant velocity, a point measured at a fraction s of the sweep was
// seen from the pose T(s_ref) * Exp((s - s_ref) * xi), where xi = Log(motion over one sweep).
// Moving every point into the frame at s_ref undoes the distortion.

#include <vector>

#include "core/scan.hpp"
#include "core/se3.hpp"

namespace lidarmesh {

// Fractions of the sweep in [0, 1] from per-point times (Scan::times, seconds since the sweep
// start) and the sweep period in seconds.
std::vector<double> sweepFractionsFromTimes(const Scan& scan, double period);

// Fractions from each point's azimuth, for scans without times (KITTI): a clockwise sweep
// (seen from above, x forward, y left) that starts and ends behind the sensor, so a point
// straight ahead is at 0.5.
std::vector<double> sweepFractionsFromAzimuth(const Scan& scan);

// The scan with each point (and normal) moved into the sensor frame at fraction `reference`
// of the sweep. `sweep_motion` is the sensor's motion over one whole sweep, in its own frame.
Scan deskew(const Scan& scan, const std::vector<double>& fractions, const SE3& sweep_motion,
            double reference);

}  // namespace lidarmesh
