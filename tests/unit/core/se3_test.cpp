#include <catch2/catch.hpp>

#include <random>

#include "core/se3.hpp"

using namespace lidarmesh;

namespace {
Vector6d randomTwist(std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector6d xi;
    for (int i = 0; i < 6; ++i) xi[i] = u(rng);
    return xi;
}
}  // namespace

TEST_CASE("SE3 exp and log are inverse", "[core][se3]") {
    std::mt19937 rng(7);
    for (const double scale : {1e-9, 1e-4, 0.1, 1.0, 3.0}) {
        for (int k = 0; k < 50; ++k) {
            Vector6d xi = randomTwist(rng, scale);
            // Keep the rotation angle below pi, where log is unique.
            if (xi.tail<3>().norm() > 3.0) xi.tail<3>() *= 3.0 / xi.tail<3>().norm();
            const Vector6d back = SE3::exp(xi).log();
            CHECK((back - xi).norm() < 1e-9 * std::max(1.0, xi.norm()));
        }
    }
}

TEST_CASE("SE3 exp of a pure translation or rotation", "[core][se3]") {
    Vector6d xi = Vector6d::Zero();
    xi << 1.0, 2.0, 3.0, 0.0, 0.0, 0.0;
    const SE3 T = SE3::exp(xi);
    CHECK(T.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    CHECK(T.rotation().isApprox(Eigen::Matrix3d::Identity()));

    xi << 0, 0, 0, 0, 0, M_PI / 2;
    const SE3 R = SE3::exp(xi);
    CHECK((R * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
    CHECK(R.angle() == Approx(M_PI / 2));
}

TEST_CASE("SE3 composition, inverse and matrix agree", "[core][se3]") {
    std::mt19937 rng(3);
    const SE3 A = SE3::exp(randomTwist(rng, 1.0));
    const SE3 B = SE3::exp(randomTwist(rng, 1.0));
    const Eigen::Vector3d p(0.3, -2.0, 5.0);
    CHECK(((A * B) * p - A * (B * p)).norm() < 1e-12);
    CHECK(((A * A.inverse()).matrix() - Eigen::Matrix4d::Identity()).norm() < 1e-12);
    CHECK(((A * B).matrix() - A.matrix() * B.matrix()).norm() < 1e-12);
    CHECK((SE3(A.matrix()).matrix() - A.matrix()).norm() == 0.0);
}

TEST_CASE("SE3 log near a half turn stays accurate", "[core][se3]") {
    Vector6d xi;
    xi << 0.5, -0.2, 0.1, 0.0, M_PI - 1e-7, 0.0;
    CHECK((SE3::exp(xi).log() - xi).norm() < 1e-6);
}

TEST_CASE("SE3 stays a rotation over long chains of compositions", "[core][se3]") {
    std::mt19937 rng(11);
    Vector6d step;
    step << 0.86, 0.01, 0.0, 0.001, -0.002, 0.03;
    SE3 a, b = SE3::exp(step);
    // Constant-velocity extrapolation, as the odometry's prediction does every frame.
    for (int i = 0; i < 5000; ++i) {
        const SE3 next = b * (a.inverse() * b);
        a = b;
        b = next;
    }
    const Eigen::Matrix3d R = b.rotation();
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(R.determinant() == Approx(1.0).epsilon(1e-12));
}
