// Deskewing undoes the simulator's motion distortion: a point measured at fraction s of the
// sweep, moved into the sweep-start frame under the true motion, lands where the sensor's
// pose at its firing time puts it.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "core/deskew.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {
sim::SimulationConfig distortedCity() {
    sim::SimulationConfig c;
    c.frames = 20;
    c.lidar.motion_distortion = true;
    c.lidar.range_noise = 0.0;
    c.ground_truth.enabled = false;
    return c;
}
}  // namespace

TEST_CASE("deskew with the true sweep motion removes the motion distortion", "[core][deskew]") {
    const sim::Simulator sim(distortedCity());
    const std::size_t k = 10;
    const double t0 = sim.frameTime(k);
    const double period = sim.frameTime(1);
    const Scan scan = sim.frame(k).scan;
    REQUIRE(scan.hasTimes());
    const SE3 start = sim.sensorPose(t0);
    const SE3 motion = start.inverse() * sim.sensorPose(t0 + period);
    REQUIRE(motion.translation().norm() > 0.5);  // the vehicle moves during the sweep

    const Scan fixed = deskew(scan, sweepFractionsFromTimes(scan, period), motion, 0.0);
    double worst_raw = 0.0, worst_fixed = 0.0;
    for (std::size_t i = 0; i < scan.size(); i += 17) {
        // Where the point really is: measured from the pose at its own firing time.
        const Eigen::Vector3d truth = sim.sensorPose(t0 + scan.times[i]) * scan.points[i];
        worst_raw = std::max(worst_raw, (start * scan.points[i] - truth).norm());
        worst_fixed = std::max(worst_fixed, (start * fixed.points[i] - truth).norm());
    }
    CHECK(worst_raw > 0.5);
    // Left over: the trajectory's change of velocity within one sweep (a constant twist
    // assumed; measured 2.1 cm at the far end of 100 m rays, against 1.2 m without deskewing).
    CHECK(worst_fixed < 0.03);
    CHECK(worst_fixed < 0.05 * worst_raw);

    // The same motion, referred to the middle of the sweep, differs by half the motion.
    const Scan middle = deskew(scan, sweepFractionsFromTimes(scan, period), motion, 0.5);
    const SE3 half = SE3::exp(0.5 * motion.log());
    CHECK((half * middle.points[0] - fixed.points[0]).norm() < 1e-3);
}

TEST_CASE("azimuth gives the sweep fraction of a clockwise sweep cut behind the sensor",
          "[core][deskew]") {
    const sim::Simulator sim(distortedCity());
    const Scan scan = sim.frame(3).scan;
    const double period = sim.frameTime(1);
    const std::vector<double> from_times = sweepFractionsFromTimes(scan, period);
    const std::vector<double> from_azimuth = sweepFractionsFromAzimuth(scan);
    std::size_t far = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        // Within a few firings (2000 a turn), apart from the cut itself where 0 meets 1.
        const double d = std::abs(from_times[i] - from_azimuth[i]);
        if (std::min(d, 1.0 - d) > 0.005) ++far;
    }
    CHECK(far < scan.size() / 1000);
    CHECK(*std::min_element(from_azimuth.begin(), from_azimuth.end()) >= 0.0);
    CHECK(*std::max_element(from_azimuth.begin(), from_azimuth.end()) <= 1.0);
}

TEST_CASE("deskew without motion or with mismatched fractions changes nothing",
          "[core][deskew]") {
    Scan scan;
    scan.points = {{10, 0, 0}, {0, 10, 1}, {-5, -5, 2}};
    const std::vector<double> fractions = sweepFractionsFromAzimuth(scan);
    const Scan same = deskew(scan, fractions, SE3::identity(), 0.0);
    for (std::size_t i = 0; i < scan.size(); ++i) CHECK((same.points[i] - scan.points[i]).norm() < 1e-12);
    Vector6d xi;
    xi << 1.0, 0, 0, 0, 0, 0.1;
    const Scan unchanged = deskew(scan, {0.5}, SE3::exp(xi), 0.0);
    CHECK((unchanged.points[2] - scan.points[2]).norm() == 0.0);
}
