// The spinning LiDAR against analytic planes: exact ranges, noise and dropout statistics, and
// motion distortion measured from the pose at each firing's time.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "sim/frame_scene.hpp"
#include "sim/spinning_lidar.hpp"
#include "sim/units.hpp"
#include "unit/sim/sim_test_support.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

LidarConfig noiseFree() {
    LidarConfig c;
    c.range_noise = 0.0;
    c.dropout = 0.0;
    return c;
}

PoseAtTime still(const SE3& pose = SE3::identity()) {
    return [pose](double) { return pose; };
}

}  // namespace

TEST_CASE("the HDL-64E pattern spans +2 to -24.9 deg in 64 beams", "[sim][lidar]") {
    const auto e = SpinningLidar::hdl64Elevations();
    REQUIRE(e.size() == 64);
    CHECK(e.front() == Approx(2.0));
    CHECK(e.back() == Approx(-24.87).margin(0.01));
    CHECK(std::is_sorted(e.rbegin(), e.rend()));
    const SpinningLidar lidar(e, LidarConfig{});
    CHECK(lidar.raysPerSweep() == 128000u);
}

TEST_CASE("a beam hitting an analytic plane returns the exact range", "[sim][lidar]") {
    // A tilted plane through (4, 1, 0) seen from a rotated, translated sensor: every point,
    // taken back to the world, lies on the plane to rounding.
    const Eigen::Vector3d n = Eigen::Vector3d(-1.0, 0.2, 0.1).normalized();
    const Eigen::Vector3d p0(4.0, 1.0, 0.0);
    const Eigen::Vector3d u = n.cross(Eigen::Vector3d::UnitZ()).normalized(), v = n.cross(u);
    const TriangleMesh plane = sim_test::quadMesh(p0 - 50 * u - 50 * v, p0 - 50 * u + 50 * v,
                                                  p0 + 50 * u + 50 * v, p0 + 50 * u - 50 * v);
    const EmbreeScene scene(plane);
    const SE3 pose(
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()).toRotationMatrix(),
        Eigen::Vector3d(0.5, -0.3, 0.2));
    const SpinningLidar lidar(SpinningLidar::hdl64Elevations(), noiseFree());
    Rng rng(1);
    Measurement m;
    lidar.measure(FrameScene(scene), still(pose), 0.0, rng, m);
    REQUIRE(m.scan.size() > 10000);
    double worst = 0.0;
    for (const auto& p : m.scan.points) worst = std::max(worst, std::abs(n.dot(pose * p - p0)));
    CHECK(worst < 1e-9);
    CHECK(m.scan.times.empty());
    CHECK(m.scan.intensities.size() == m.scan.size());
    // The noise-free observed hits are on the plane too.
    for (const auto& h : m.observed) REQUIRE(std::abs(n.dot(h.point - p0)) < 1e-9);
}

TEST_CASE("range noise and dropouts follow their configuration", "[sim][lidar]") {
    const EmbreeScene scene(sim_test::wallAt(10.0));
    LidarConfig c;
    c.range_noise = 0.05;
    c.dropout = 0.2;
    c.max_range = 1000.0;
    const SpinningLidar lidar(SpinningLidar::hdl64Elevations(), c);
    Rng rng(42);
    Measurement m;
    lidar.measure(FrameScene(scene), still(), 0.0, rng, m);

    // Points are range * direction, so the true range along the same direction is
    // 10 / direction.x.
    std::vector<double> residual;
    for (const auto& p : m.scan.points) residual.push_back(p.norm() - 10.0 / p.normalized().x());
    REQUIRE(residual.size() > 20000);
    const double sigma = sim_test::stddev(residual);
    CHECK(std::abs(sigma / 0.05 - 1.0) < 0.03);
    CHECK(std::abs(sim_test::mean(residual)) < 4.0 * 0.05 / std::sqrt(double(residual.size())));

    // Returns are lost at the configured rate; the ground truth still sees every hit.
    const double kept = double(m.scan.size()) / double(m.observed.size());
    CHECK(kept == Approx(0.8).margin(0.01));
}

TEST_CASE("motion distortion casts every firing from the pose at its time", "[sim][lidar]") {
    const EmbreeScene scene(sim_test::wallAt(15.0, 200.0));
    // Driving forwards at 10 m/s while turning at 0.5 rad/s: 1 m and 2.9 deg in a sweep.
    const PoseAtTime moving = [](double t) {
        return SE3(Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                   Eigen::Vector3d(10.0 * t, 0.0, 0.0));
    };
    LidarConfig c = noiseFree();
    c.motion_distortion = true;
    c.azimuth_steps = 1000;
    const SpinningLidar lidar(SpinningLidar::uniformElevations(16, 10.0, -10.0), c);
    Rng rng(1);
    Measurement m;
    lidar.measure(FrameScene(scene), moving, 0.0, rng, m);
    REQUIRE(m.scan.hasTimes());
    CHECK(std::is_sorted(m.scan.times.begin(), m.scan.times.end()));
    CHECK(m.scan.times.front() >= 0.0);
    CHECK(m.scan.times.back() < 0.1);
    CHECK(m.scan.times.back() > 0.05);  // the wall fills the front half of the sweep

    double skew = 0.0;
    for (std::size_t i = 0; i < m.scan.size(); ++i) {
        // Reported in the sensor frame at its firing's time, the point lies on the beam of its
        // firing, and from the pose at that time on the wall.
        const Eigen::Vector3d& q = m.scan.points[i];
        const double t = m.scan.times[i];
        REQUIRE(std::abs((moving(t) * q).x() - 15.0) < 1e-9);
        skew = std::max(skew, std::abs(q.x() - 15.0));
        const double firing = std::round(t / 0.1 * c.azimuth_steps);
        const double expected = kPi - 2.0 * kPi * firing / c.azimuth_steps;
        REQUIRE(std::abs(std::remainder(std::atan2(q.y(), q.x()) - expected, 2.0 * kPi)) < 1e-9);
    }
    // Read as one frame (the sweep start's), the wall is skewed by the motion during the sweep.
    CHECK(skew > 0.5);

    // Without distortion the same motion gives a sweep taken from the start pose alone.
    c.motion_distortion = false;
    Measurement still_sweep;
    SpinningLidar(SpinningLidar::uniformElevations(16, 10.0, -10.0), c)
        .measure(FrameScene(scene), moving, 0.0, rng, still_sweep);
    CHECK(still_sweep.scan.times.empty());
    for (const auto& p : still_sweep.scan.points) REQUIRE(std::abs(p.x() - 15.0) < 1e-9);
}

TEST_CASE("the dense pass is twice as fine, noise free, and records only what it sees",
          "[sim][lidar]") {
    LidarConfig c;
    const SpinningLidar lidar(SpinningLidar::hdl64Elevations(), c);
    const auto dense = lidar.densePass(2);
    const EmbreeScene scene(sim_test::wallAt(5.0));
    Rng rng(3);
    Measurement a, b;
    lidar.measure(FrameScene(scene), still(), 0.0, rng, a);
    dense->measure(FrameScene(scene), still(), 0.0, rng, b);
    CHECK(b.observed.size() == Approx(4.0 * a.observed.size()).epsilon(0.05));
    CHECK(b.scan.empty());  // it only looks
    for (const auto& h : b.observed) REQUIRE(std::abs(h.point.x() - 5.0) < 1e-9);
}
