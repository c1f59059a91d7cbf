// Scan Context (modules/loop_closure/scan_context.hpp): a yaw of the sensor is a column shift
// of the descriptor, so the same place seen turned matches at distance ~0 with that yaw, and
// another place does not.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "loop_closure/scan_context.hpp"

using namespace lidarmesh;

namespace {

// A street-like scene: ground, and boxes of random heights around the sensor.
std::vector<Eigen::Vector3d> scene(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 40; ++i) {
        const Eigen::Vector3d centre(70.0 * u(rng), 70.0 * u(rng), 0.0);
        const double height = 3.0 + 10.0 * (u(rng) + 1.0);
        for (int k = 0; k < 400; ++k) {
            points.emplace_back(centre.x() + 2.0 * u(rng), centre.y() + 2.0 * u(rng),
                                -1.7 + 0.5 * (u(rng) + 1.0) * height);
        }
    }
    for (int k = 0; k < 20000; ++k) points.emplace_back(80.0 * u(rng), 80.0 * u(rng), -1.7);
    return points;
}

std::vector<Eigen::Vector3d> turned(const std::vector<Eigen::Vector3d>& points, double yaw) {
    // The sensor turned by `yaw`: the world seen from it turns by -yaw.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : points) out.push_back(R * p);
    return out;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

TEST_CASE("scan context: a yaw is a column shift, recovered with distance near 0",
          "[loop_closure][scan_context]") {
    const ScanContextParams params;  // 20 x 60, 80 m
    const auto points = scene(1);
    const ScanContext candidate = makeScanContext(points, params);
    for (const double deg : {0.0, 30.0, 90.0, -138.0, 174.0}) {
        INFO("yaw " << deg << " deg");
        const double yaw = deg * M_PI / 180.0;
        const ScanContext query = makeScanContext(turned(points, yaw), params);
        const ScanContextMatch m = matchScanContexts(query, candidate);
        // Whole sectors (6 deg) move whole columns: the same bins, up to a point on an edge.
        CHECK(m.distance < 0.02);
        CHECK(std::abs(wrap(m.yaw - yaw)) < 0.5 * 2.0 * M_PI / params.sectors + 1e-9);
        // The ring key does not change with yaw.
        for (std::size_t r = 0; r < query.ring_key.size(); ++r) {
            CHECK(query.ring_key[r] == Approx(candidate.ring_key[r]).margin(0.05));
        }
    }
    // Between sectors (3 deg off): the nearest shift, and a distance below the detector's 0.25
    // threshold (measured 0.19: boxes at 70 m straddle sector edges).
    const ScanContext half = makeScanContext(turned(points, 33.0 * M_PI / 180.0), params);
    const ScanContextMatch m = matchScanContexts(half, candidate);
    CHECK(m.distance < 0.25);
    CHECK(std::abs(wrap(m.yaw - 33.0 * M_PI / 180.0)) <= 2.0 * M_PI / params.sectors + 1e-9);
}

TEST_CASE("scan context: another place is farther than the same place turned",
          "[loop_closure][scan_context]") {
    const ScanContextParams params;
    const ScanContext a = makeScanContext(scene(1), params);
    const ScanContext b = makeScanContext(scene(2), params);
    const ScanContext a_turned = makeScanContext(turned(scene(1), 1.0), params);
    const double same = matchScanContexts(a_turned, a).distance;
    const double other = matchScanContexts(b, a).distance;
    INFO("same place " << same << ", other place " << other);
    // Measured: 0.18 for the same place turned 1 rad (not a whole sector), 0.56 for another.
    CHECK(other > 0.4);
    CHECK(other > 2.0 * same);
}
