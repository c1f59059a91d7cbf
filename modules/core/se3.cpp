#include "core/se3.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    if (theta < 1e-12) return Eigen::Matrix3d::Identity() + hat(phi);
    return Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
    // AngleAxis is robust near 0 and pi, where the trace formula loses precision.
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

namespace {
// Left Jacobian of SO(3) and its inverse (Barfoot, Eq. 7.77 and 7.81).
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    const Eigen::Matrix3d W = hat(phi);
    if (theta < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
    const double t2 = theta * theta;
    return Eigen::Matrix3d::Identity() + (1.0 - std::cos(theta)) / t2 * W +
           (theta - std::sin(theta)) / (t2 * theta) * W * W;
}

Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    const Eigen::Matrix3d W = hat(phi);
    if (theta < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 12.0;
    const double half = 0.5 * theta;
    const double cot = std::cos(half) / std::sin(half);
    return Eigen::Matrix3d::Identity() - 0.5 * W + (1.0 - half * cot) / (theta * theta) * W * W;
}
}  // namespace

SE3::SE3(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) : R_(R), t_(t) {}

SE3::SE3(const Eigen::Matrix4d& T) : R_(T.topLeftCorner<3, 3>()), t_(T.topRightCorner<3, 1>()) {}

SE3 SE3::exp(const Vector6d& xi) {
    const Eigen::Vector3d rho = xi.head<3>();
    const Eigen::Vector3d phi = xi.tail<3>();
    return SE3(expSO3(phi), leftJacobian(phi) * rho);
}

Vector6d SE3::log() const {
    Vector6d xi;
    const Eigen::Vector3d phi = logSO3(R_);
    xi.head<3>() = leftJacobianInverse(phi) * t_;
    xi.tail<3>() = phi;
    return xi;
}

SE3 SE3::operator*(const SE3& o) const {
    const Eigen::Quaterniond q(R_ * o.R_);
    return SE3(q.normalized().toRotationMatrix(), R_ * o.t_ + t_);
}

Eigen::Matrix4d SE3::matrix() const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R_;
    T.topRightCorner<3, 1>() = t_;
    return T;
}

double SE3::angle() const {
    const double c = std::clamp((R_.trace() - 1.0) * 0.5, -1.0, 1.0);
    return std::acos(c);
}

}  // namespace lidarmesh
