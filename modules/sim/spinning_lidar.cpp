#include "sim/spinning_lidar.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

namespace lidarmesh::sim {

void LidarConfig::validate(const ConfigNode& node) const {
    require(beams >= 1 && beams <= 1024, node, "beams", "in [1, 1024]", beams);
    require(fov_up <= 90.0 && fov_up > fov_down && fov_down >= -90.0, node, "fov_up",
            "in (fov_down, 90] with fov_down >= -90", fov_up);
    require(azimuth_steps >= 4 && azimuth_steps <= 100000, node, "azimuth_steps",
            "in [4, 100000]", azimuth_steps);
    require(rate > 0.0 && rate <= 100.0, node, "rate", "in (0, 100] Hz", rate);
    require(min_range >= 0.0, node, "min_range", ">= 0", min_range);
    require(max_range > min_range, node, "max_range", "> min_range", max_range);
    require(range_noise >= 0.0 && range_noise <= 1.0, node, "range_noise", "in [0, 1] m",
            range_noise);
    require(dropout >= 0.0 && dropout < 1.0, node, "dropout", "in [0, 1)", dropout);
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

Measurement SpinningLidar::measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0,
                                   Rng& rng) const {
    const std::size_t beams = elevations_.size();
    const int steps = config_.azimuth_steps;
    const bool distort = config_.motion_distortion;
    const SE3 start_pose = pose_at(t0);

    // World-frame rays: one origin for the sweep, or one per firing.
    std::vector<Eigen::Vector3d> origins, world_dirs(directions_.size());
    std::vector<double> firing_time(steps, 0.0);
    if (distort) origins.resize(directions_.size());
    for (int c = 0; c < steps; ++c) {
        SE3 pose = start_pose;
        if (distort) {
            firing_time[c] = period() * c / steps;
            pose = pose_at(t0 + firing_time[c]);
        }
        for (std::size_t b = 0; b < beams; ++b) {
            const std::size_t k = c * beams + b;
            world_dirs[k] = pose.rotation() * directions_[k];
            if (distort) origins[k] = pose.translation();
        }
    }
    if (!distort) origins = {start_pose.translation()};

    std::vector<SceneHit> hits;
    scene.intersect(origins, world_dirs, 0.0, config_.max_range, hits);

    Measurement m;
    Scan& scan = m.scan;
    scan.stamp = t0;
    scan.points.reserve(hits.size());
    scan.intensities.reserve(hits.size());
    if (distort) scan.times.reserve(hits.size());
    m.observed.reserve(hits.size());
    const SE3 world_to_start = start_pose.inverse();
    for (std::size_t k = 0; k < hits.size(); ++k) {
        const SceneHit& h = hits[k];
        if (!h.hit() || h.ray.t < config_.min_range) continue;
        const Eigen::Vector3d& o = origins[distort ? k : 0];
        if (!h.moving) m.observed.push_back({o + h.ray.t * world_dirs[k], o, h.ray.triangle});
        if (config_.dropout > 0.0 && rng.chance(config_.dropout)) continue;
        const double range =
            config_.range_noise > 0.0 ? h.ray.t + rng.normal(config_.range_noise) : h.ray.t;
        if (range <= 0.0) continue;
        // Without motion the point is exactly range * direction in the sensor frame.
        scan.points.push_back(distort ? Eigen::Vector3d(world_to_start * (o + range * world_dirs[k]))
                                      : Eigen::Vector3d(range * directions_[k]));
        if (distort) scan.times.push_back(firing_time[k / beams]);
        // Lambertian remission, a stand-in for KITTI's reflectance channel.
        scan.intensities.push_back(static_cast<float>(std::abs(h.ray.normal.dot(world_dirs[k]))));
    }
    return m;
}

std::unique_ptr<SensorModel> SpinningLidar::densePass(int factor) const {
    LidarConfig dense = config_;
    dense.azimuth_steps *= factor;
    dense.range_noise = 0.0;
    dense.dropout = 0.0;
    dense.motion_distortion = false;
    const auto [lo, hi] = std::minmax_element(elevations_.begin(), elevations_.end());
    const int beams = static_cast<int>(elevations_.size()) * factor;
    return std::make_unique<SpinningLidar>(uniformElevations(beams, *hi, *lo), dense);
}

}  // namespace lidarmesh::sim
