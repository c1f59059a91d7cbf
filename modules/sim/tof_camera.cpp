#include "sim/tof_camera.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

namespace lidarmesh::sim {

void TofConfig::validate(const ConfigNode& node) const {
    require(width >= 2 && width <= 4096, node, "width", "in [2, 4096]", width);
    require(height >= 2 && height <= 4096, node, "height", "in [2, 4096]", height);
    require(fov_horizontal > 0.0 && fov_horizontal < 170.0, node, "fov_horizontal", "in (0, 170)",
            fov_horizontal);
    require(fov_vertical > 0.0 && fov_vertical < 170.0, node, "fov_vertical", "in (0, 170)",
            fov_vertical);
    require(rate > 0.0 && rate <= 1000.0, node, "rate", "in (0, 1000] Hz", rate);
    require(min_range >= 0.0, node, "min_range", ">= 0", min_range);
    require(max_range > min_range, node, "max_range", "> min_range", max_range);
    require(relative_noise >= 0.0 && relative_noise <= 0.5, node, "relative_noise", "in [0, 0.5]",
            relative_noise);
    require(dropout >= 0.0 && dropout < 1.0, node, "dropout", "in [0, 1)", dropout);
    require(flying_pixels >= 0.0 && flying_pixels <= 1.0, node, "flying_pixels", "in [0, 1]",
            flying_pixels);
    require(edge_threshold > 0.0, node, "edge_threshold", "> 0", edge_threshold);
}

TofCamera::TofCamera(const TofConfig& config) : config_(config) {
    const double fx = 0.5 * config_.width / std::tan(0.5 * deg2rad(config_.fov_horizontal));
    const double fy = 0.5 * config_.height / std::tan(0.5 * deg2rad(config_.fov_vertical));
    directions_.reserve(static_cast<std::size_t>(config_.width) * config_.height);
    for (int v = 0; v < config_.height; ++v) {
        for (int u = 0; u < config_.width; ++u) {
            // Pixel centres; image right is the sensor's -y, image down its -z.
            const double right = (u + 0.5 - 0.5 * config_.width) / fx;
            const double down = (v + 0.5 - 0.5 * config_.height) / fy;
            directions_.push_back(Eigen::Vector3d(1.0, -right, -down).normalized());
        }
    }
}

void TofCamera::measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0, Rng& rng,
                        Measurement& m) const {
    const int w = config_.width, h = config_.height;
    const SE3 pose = pose_at(t0);
    RayBatch& rays = m.rays;
    rays.origins.assign(1, pose.translation());
    rays.directions.resize(directions_.size());
    for (std::size_t k = 0; k < directions_.size(); ++k) {
        rays.directions[k] = pose.rotation() * directions_[k];
    }
    scene.intersect(rays, 0.0, config_.max_range);

    m.clear();
    std::vector<double> range(rays.hits.size(), -1.0);
    for (std::size_t k = 0; k < rays.hits.size(); ++k) {
        const RayHit& hit = rays.hits[k];
        if (!hit.hit() || hit.t < config_.min_range) continue;
        range[k] = hit.t;
        if (!rays.moving[k]) {
            m.observed.push_back({pose.translation() + hit.t * rays.directions[k],
                                  pose.translation(), hit.triangle});
        }
    }

    if (observed_only_) return;

    // Flying pixels: a pixel beside a depth jump mixes the two surfaces' returns, and reports
    // a distance anywhere between them.
    std::vector<double> measured = range;
    for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
            const int k = v * w + u;
            if (range[k] < 0.0) continue;
            double jump = 0.0, other = 0.0;
            const int nu[4] = {u - 1, u + 1, u, u};
            const int nv[4] = {v, v, v - 1, v + 1};
            for (int n = 0; n < 4; ++n) {
                if (nu[n] < 0 || nu[n] >= w || nv[n] < 0 || nv[n] >= h) continue;
                const double r = range[nv[n] * w + nu[n]];
                if (r < 0.0) continue;
                const double rel = std::abs(r - range[k]) / std::min(r, range[k]);
                if (rel > jump) {
                    jump = rel;
                    other = r;
                }
            }
            if (jump > config_.edge_threshold && rng.chance(config_.flying_pixels)) {
                measured[k] = range[k] + rng.uniform() * (other - range[k]);
            }
        }
    }

    Scan& scan = m.scan;
    scan.stamp = t0;
    scan.width = w;
    scan.height = h;
    for (std::size_t k = 0; k < measured.size(); ++k) {
        if (measured[k] < 0.0) continue;
        if (config_.dropout > 0.0 && rng.chance(config_.dropout)) continue;
        const double r = config_.relative_noise > 0.0
                             ? measured[k] * (1.0 + rng.normal(config_.relative_noise))
                             : measured[k];
        if (r <= 0.0) continue;
        scan.points.push_back(r * directions_[k]);
        scan.pixels.push_back(static_cast<int>(k));
    }
}

std::unique_ptr<SensorModel> TofCamera::densePass(int factor) const {
    TofConfig dense = config_;
    dense.width *= factor;
    dense.height *= factor;
    dense.relative_noise = 0.0;
    dense.dropout = 0.0;
    dense.flying_pixels = 0.0;
    auto pass = std::make_unique<TofCamera>(dense);
    pass->observed_only_ = true;
    return pass;
}

}  // namespace lidarmesh::sim
