#include "core/deskew.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh {

std::vector<double> sweepFractionsFromTimes(const Scan& scan, double period) {
    std::vector<double> s(scan.times.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::clamp(scan.times[i] / period, 0.0, 1.0);
    return s;
}

std::vector<double> sweepFractionsFromAzimuth(const Scan& scan) {
    std::vector<double> s(scan.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Eigen::Vector3d d = scan.points[i] - scan.origin;
        s[i] = 0.5 * (1.0 - std::atan2(d.y(), d.x()) / M_PI);
    }
    return s;
}

Scan deskew(const Scan& scan, const std::vector<double>& fractions, const SE3& sweep_motion,
            double reference) {
    Scan out = scan;
    if (fractions.size() != scan.size()) return out;
    // One pose per 1/4096 of the sweep instead of one exponential per point: the pose error is
    // at most 1/8192 of the sweep's motion (0.1 mm at 1 m a sweep).
    constexpr int kBins = 4096;
    const Vector6d xi = sweep_motion.log();
    std::vector<SE3> poses(kBins + 1);
    for (int b = 0; b <= kBins; ++b) {
        poses[b] = SE3::exp((static_cast<double>(b) / kBins - reference) * xi);
    }
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double s = std::clamp(fractions[i], 0.0, 1.0);
        const SE3& T = poses[static_cast<int>(std::lround(s * kBins))];
        out.points[i] = T * scan.points[i];
        if (scan.hasNormals()) out.normals[i] = T.rotation() * scan.normals[i];
    }
    return out;
}

}  // namespace lidarmesh
