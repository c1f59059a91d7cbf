#pragma once
// Rigid-body transform in SE(3): rotation R and translation t, applied as x' = R x + t.
// The tangent vector is ordered (rho, phi): translation part first, rotation part second,
// with exp/log the closed forms of Barfoot, "State Estimation for Robotics", Sec. 7.1.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lidarmesh {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Skew-symmetric matrix: hat(a) * b == a.cross(b).
Eigen::Matrix3d hat(const Eigen::Vector3d& v);

// SO(3) exponential (Rodrigues) and logarithm; log returns the axis-angle vector.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi);
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

class SE3 {
public:
    SE3() = default;
    SE3(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);
    explicit SE3(const Eigen::Matrix4d& T);

    static SE3 identity() { return SE3(); }
    static SE3 exp(const Vector6d& xi);
    Vector6d log() const;

    const Eigen::Matrix3d& rotation() const { return R_; }
    const Eigen::Vector3d& translation() const { return t_; }
    Eigen::Matrix4d matrix() const;

    SE3 inverse() const { return SE3(R_.transpose(), -(R_.transpose() * t_)); }
    // Re-orthonormalises the product: rounding in long chains of compositions (a trajectory,
    // a constant-velocity prediction) would otherwise grow into a visible non-rotation.
    SE3 operator*(const SE3& o) const;
    Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return R_ * p + t_; }

    // Rotation angle in radians, in [0, pi].
    double angle() const;

private:
    Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t_ = Eigen::Vector3d::Zero();
};

}  // namespace lidarmesh
