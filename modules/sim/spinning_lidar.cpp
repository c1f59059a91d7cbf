#include "sim/spinning_lidar.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

namespace lidarmesh::sim {

void LidarConfig::validate(const ConfigNode& node) const {
    require(beams >= 1 && beams <= 1024, node, "beams", "in [1, 1024]", beams);
    require(fov_up <= 90.0 && fov_up > fov_down && fov_down >= -90.0, node, "fov_up",
            "in (fov_down, 90] with fov_down >= -90", fov_up);
    require(azimuth_steps >= 4 && azimuth_steps <= 100000, node, "azimuth_steps", "in [4, 100000]",
            azimuth_steps);
    require(rate > 0.0 && rate <= 100.0, node, "rate", "in (0, 100] Hz", rate);
    require(min_range >= 0.0, node, "min_range", ">= 0", min_range);
    require(max_range > min_range, node, "max_range", "> min_range", max_range);
    require(range_noise >= 0.0 && range_noise <= 1.0, node, "range_noise", "in [0, 1] m",
            range_noise);
    require(dropout >= 0.0 && dropout < 1.0, node, "dropout", "in [0, 1)", dropout);
    require(foliage_depth >= 0.0 && foliage_depth <= 5.0, node, "foliage_depth", "in [0, 5] m",
            foliage_depth);
    require(foliage_pass >= 0.0 && foliage_pass < 1.0, node, "foliage_pass", "in [0, 1)",
            foliage_pass);
}

std::vector<double> SpinningLidar::hdl64Elevations() {
    std::vector<double> e;
    for (int k = 0; k < 32; ++k) e.push_back(2.0 - k / 3.0);
    for (int k = 0; k < 32; ++k) e.push_back(-8.87 - k * (16.0 / 31.0));
    return e;
}

std::vector<double> SpinningLidar::uniformElevations(int beams, double up, double down) {
    if (beams == 1) return {0.5 * (up + down)};
    std::vector<double> e(beams);
    for (int k = 0; k < beams; ++k) e[k] = up + (down - up) * k / (beams - 1);
    return e;
}

SpinningLidar::SpinningLidar(std::vector<double> elevations_deg, const LidarConfig& config)
    : elevations_(std::move(elevations_deg)), config_(config) {
    const int steps = config_.azimuth_steps;
    directions_.reserve(static_cast<std::size_t>(steps) * elevations_.size());
    for (int c = 0; c < steps; ++c) {
        const double azimuth = kPi - 2.0 * kPi * c / steps;  // clockwise from behind
        for (const double e : elevations_) {
            const double el = deg2rad(e);
            directions_.emplace_back(std::cos(el) * std::cos(azimuth),
                                     std::cos(el) * std::sin(azimuth), std::sin(el));
        }
    }
}

void SpinningLidar::measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0, Rng& rng,
                            Measurement& m) const {
    const std::size_t beams = elevations_.size();
    const int steps = config_.azimuth_steps;
    const bool distort = config_.motion_distortion;
    const bool leaves = config_.foliage_depth > 0.0 || config_.foliage_pass > 0.0;
    const SE3 start_pose = pose_at(t0);

    // World-frame rays: one origin for the sweep, or one per firing.
    RayBatch& rays = m.rays;
    rays.directions.resize(directions_.size());
    rays.origins.assign(1, start_pose.translation());
    if (distort) rays.origins.resize(directions_.size());
    for (int c = 0; c < steps; ++c) {
        const SE3 pose = distort ? pose_at(t0 + firingTime(c)) : start_pose;
        for (std::size_t b = 0; b < beams; ++b) {
            const std::size_t k = c * beams + b;
            rays.directions[k] = pose.rotation() * directions_[k];
            if (distort) rays.origins[k] = pose.translation();
        }
    }
    scene.intersect(rays, 0.0, config_.max_range);

    m.clear();
    Scan& scan = m.scan;
    scan.stamp = t0;
    for (std::size_t k = 0; k < rays.hits.size(); ++k) {
        const RayHit& h = rays.hits[k];
        if (!h.hit() || h.t < config_.min_range) continue;
        const Eigen::Vector3d& o = rays.origin(k);
        const Eigen::Vector3d& d = rays.directions[k];
        // The ground truth is the surface hit; on foliage that is the crown's envelope, which
        // is what a map of the tree should converge to, while the returns scatter behind it.
        if (!rays.moving[k]) m.observed.push_back({o + h.t * d, o, h.triangle});
        if (observed_only_) continue;
        if (config_.dropout > 0.0 && rng.chance(config_.dropout)) continue;
        double range = h.t;
        if (leaves && !rays.moving[k] && scene.isFoliage(h.triangle)) {
            // In a canopy of uniform leaf density the first leaf along a ray lies at an
            // exponential depth (Beer-Lambert; Monsi and Saeki 1953), and some rays find a gap.
            if (config_.foliage_pass > 0.0 && rng.chance(config_.foliage_pass)) continue;
            if (config_.foliage_depth > 0.0) range += rng.exponential(config_.foliage_depth);
        }
        if (config_.range_noise > 0.0) range += rng.normal(config_.range_noise);
        if (range <= 0.0) continue;
        // range * direction in the sensor frame at the firing's time, as a LiDAR driver
        // reports it: with motion, a sweep's points are then in as many frames as firings.
        scan.points.push_back(range * directions_[k]);
        if (distort) scan.times.push_back(firingTime(static_cast<int>(k / beams)));
        // Lambertian remission, a stand-in for KITTI's reflectance channel.
        scan.intensities.push_back(static_cast<float>(std::abs(h.normal.dot(d))));
    }
}

std::unique_ptr<SensorModel> SpinningLidar::densePass(int factor) const {
    LidarConfig dense = config_;
    dense.azimuth_steps *= factor;
    dense.range_noise = 0.0;
    dense.dropout = 0.0;
    dense.foliage_depth = 0.0;
    dense.foliage_pass = 0.0;
    dense.motion_distortion = false;
    const auto [lo, hi] = std::minmax_element(elevations_.begin(), elevations_.end());
    const int beams = static_cast<int>(elevations_.size()) * factor;
    auto pass = std::make_unique<SpinningLidar>(uniformElevations(beams, *hi, *lo), dense);
    pass->observed_only_ = true;
    return pass;
}

}  // namespace lidarmesh::sim
