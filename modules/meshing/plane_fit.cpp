#include "meshing/plane_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace lidarmesh {

PlaneFit fitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin) {
    PlaneFit fit;
    fit.points = points.size();
    if (points.size() < 3) return fit;
    const double n = static_cast<double>(points.size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= n;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    cov /= n;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
    if (!(eigen.eigenvalues()[1] > 0.0)) return PlaneFit{fit.points};
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    if (normal.dot(origin - mean) < 0.0) normal = -normal;
    fit.centroid = mean;
    fit.normal = normal;
    fit.rms = std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));

    // Range of each point and of the plane along the same ray (rays parallel to the plane, or
    // points at the origin, have no plane range and are skipped).
    const double plane_offset = normal.dot(mean - origin);
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, m = 0;
    for (const auto& p : points) {
        const Eigen::Vector3d d = p - origin;
        const double range = d.norm();
        if (!(range > 0.0)) continue;
        const double cos_incidence = normal.dot(d) / range;
        if (std::abs(cos_incidence) < 1e-6) continue;
        const double plane_range = plane_offset / cos_incidence;
        sa += range;
        sb += plane_range;
        saa += range * range;
        sbb += plane_range * plane_range;
        sab += range * plane_range;
        ++m;
    }
    if (m < 2) return fit;
    const double va = saa - sa * sa / m, vb = sbb - sb * sb / m, cab = sab - sa * sb / m;
    if (va > 0.0 && vb > 0.0) fit.correlation = cab / std::sqrt(va * vb);
    return fit;
}

}  // namespace lidarmesh
