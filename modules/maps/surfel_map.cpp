#include "maps/surfel_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "maps/detail/surfel_export.hpp"

namespace lidarmesh {

namespace {

constexpr double kPi = 3.14159265358979323846;
// SuMa's upper bound of the stability log-odds (update_surfels.vert).
constexpr float kMaxLogOdds = 20.0F;

double logOdds(double p) { return std::log(p / (1.0 - p)); }

// One scan point, its radius and what it was associated with.
struct Measurement {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
    float radius = 0.0F;
    bool valid = false;
    Surfel* match = nullptr;     // the nearest compatible surfel covering the point
    Surfel* conflict = nullptr;  // else the nearest covering one that disagrees
    double plane_distance = 0.0;
    double angle_sine = 0.0;
};

}  // namespace

void SurfelMap::Config::validate(const ConfigNode& node) const {
    require(cell_size > 0.0, node, "cell_size", "> 0", cell_size);
    require(pixel_size > 0.0, node, "pixel_size", "> 0", pixel_size);
    require(min_radius > 0.0, node, "min_radius", "> 0", min_radius);
    require(max_radius >= min_radius, node, "max_radius", ">= min_radius", max_radius);
    require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
    require(max_angle > 0.0 && max_angle < 90.0, node, "max_angle", "in (0, 90)", max_angle);
    require(p_prior > 0.0 && p_prior < 1.0, node, "p_prior", "in (0, 1)", p_prior);
    require(p_stable > p_prior && p_stable < 1.0, node, "p_stable", "in (p_prior, 1)", p_stable);
    require(p_unstable > 0.0 && p_unstable < p_prior, node, "p_unstable", "in (0, p_prior)",
            p_unstable);
    require(sigma_angle > 0.0, node, "sigma_angle", "> 0", sigma_angle);
    require(sigma_distance > 0.0, node, "sigma_distance", "> 0", sigma_distance);
    require(unstable_age >= 1, node, "unstable_age", ">= 1", unstable_age);
    require(max_weight >= 1.0, node, "max_weight", ">= 1", max_weight);
}

void SurfelMap::integrate(const Scan& scan, const SE3& pose) {
    if (scan.empty()) return;
    if (!scan.hasNormals()) {
        throw DataError(
            "map: {type: surfel} needs scan normals; set normals: {type: range_image} or "
            "{type: pca}");
    }
    const int now = scans_++;
    const Eigen::Vector3d origin = pose * scan.origin;
    const Eigen::Matrix3d R = pose.rotation();
    const double pixel = config_.pixel_size * kPi / 180.0;
    const double cos_max_angle = std::cos(config_.max_angle * kPi / 180.0);
    const double c = config_.cell_size;

    // Association, in parallel: the map is only read.
    std::vector<Measurement> m(scan.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scan.size(), 1024), [&](const auto& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
            if (scan.normals[i].squaredNorm() == 0.0) continue;
            Measurement& z = m[i];
            z.point = pose * scan.points[i];
            z.normal = (R * scan.normals[i]).normalized();
            const Eigen::Vector3d ray = origin - z.point;
            const double range = ray.norm();
            if (range <= 0.0) continue;
            // SuMa's measurement radius (get_radius in update_surfels.vert).
            const double incidence = std::clamp(z.normal.dot(ray) / range, 0.5, 1.0);
            const double radius = std::sqrt(2.0) * range * pixel / incidence;
            if (radius > config_.max_radius) continue;
            z.radius = static_cast<float>(std::max(radius, config_.min_radius));
            z.valid = true;
            const Voxel base(static_cast<int>(std::floor(z.point.x() / c - 0.5)),
                             static_cast<int>(std::floor(z.point.y() / c - 0.5)),
                             static_cast<int>(std::floor(z.point.z() / c - 0.5)));
            double best = std::numeric_limits<double>::max();
            double best_conflict = best;
            for (int k = 0; k < 8; ++k) {
                const auto it = cells_.find(Voxel(base + Voxel(k & 1, (k >> 1) & 1, (k >> 2) & 1)));
                if (it == cells_.end()) continue;
                for (const Surfel& s : it->second.surfels) {
                    const Eigen::Vector3d d = z.point - s.position;
                    const double along = s.normal.dot(d);
                    // The disc nearest in its plane wins, as the surfel rendered into the
                    // point's pixel does in SuMa; the distance along the normal would favour
                    // the surfels whose error matches this measurement's noise.
                    const double d2 = d.squaredNorm() - along * along;
                    if (d2 > double(s.radius) * s.radius) continue;  // off the disc
                    const bool compatible = std::abs(along) < config_.max_distance &&
                                            s.normal.dot(z.normal) >= cos_max_angle;
                    if (compatible && d2 < best) {
                        best = d2;
                        z.match = const_cast<Surfel*>(&s);
                        z.plane_distance = std::abs(along);
                        z.angle_sine = s.normal.cross(z.normal).norm();
                    } else if (!compatible && d2 < best_conflict) {
                        best_conflict = d2;
                        z.conflict = const_cast<Surfel*>(&s);
                    }
                }
            }
            // A disagreeing surfel loses stability when nothing agrees with the measurement, or
            // when the ray passes through it (it lies between the sensor and the point).
            if (z.match && z.conflict &&
                (z.conflict->position - origin).norm() >= range - config_.max_distance) {
                z.conflict = nullptr;
            }
        }
    });

    // Fusion and stability, serially; at most one stability update per surfel and scan.
    const double prior = logOdds(config_.p_prior);
    const double p_max = 1.0 - 1e-6;
    for (Measurement& z : m) {
        Surfel* s = z.match;
        if (!s) continue;
        const double w = std::min(1.0, std::pow(double(s->radius) / z.radius, 2));
        const double weight = s->weight;
        const double sum = weight + w;
        s->position = (weight * s->position + w * z.point) / sum;
        s->normal = (weight * s->normal + w * z.normal).normalized();
        s->weight = static_cast<float>(std::min(config_.max_weight, sum));
        s->radius = std::min(s->radius, z.radius);
        s->updated = now;
        if (s->checked == now) continue;
        s->checked = now;
        const double a = z.angle_sine, d = z.plane_distance;
        const double p = std::clamp(
            config_.p_stable * std::exp(-a * a / (config_.sigma_angle * config_.sigma_angle)) *
                std::exp(-d * d / (config_.sigma_distance * config_.sigma_distance)),
            config_.p_unstable, p_max);
        s->log_odds = std::min(kMaxLogOdds, static_cast<float>(s->log_odds + logOdds(p) - prior));
    }
    const float penalty = static_cast<float>(logOdds(config_.p_unstable) - prior);
    for (Measurement& z : m) {
        if (!z.conflict || z.conflict->checked == now) continue;
        z.conflict->checked = now;
        z.conflict->log_odds += penalty;
    }
    // New surfels for the measurements nothing took (this may move surfels within a cell's
    // vector, so it comes after every pointer above was used).
    for (const Measurement& z : m) {
        if (!z.valid || z.match) continue;
        Surfel s;
        s.position = z.point;
        s.normal = z.normal;
        s.radius = z.radius;
        s.log_odds = static_cast<float>(prior);
        s.weight = 1.0F;
        s.created = now;
        s.updated = now;
        cells_[voxelOf(z.point, c)].surfels.push_back(s);
        ++count_;
    }
    removeUnstable(now);
    rebuildCloud();
}

void SurfelMap::removeUnstable(int now) {
    const auto unstable = static_cast<float>(logOdds(config_.p_unstable));
    for (auto it = cells_.begin(); it != cells_.end();) {
        auto& v = it->second.surfels;
        const std::size_t before = v.size();
        v.erase(std::remove_if(v.begin(), v.end(),
                               [&](const Surfel& s) {
                                   return s.log_odds < unstable ||
                                          (s.log_odds < 0.0F &&
                                           now - s.updated >= config_.unstable_age);
                               }),
                v.end());
        count_ -= before - v.size();
        it = v.empty() ? cells_.erase(it) : std::next(it);
    }
}

void SurfelMap::rebuildCloud() {
    // A new cloud object, so an association holding the previous one stays valid.
    auto cloud = std::make_shared<PointCloud>();
    cloud->points.reserve(count_);
    cloud->normals.reserve(count_);
    for (const auto& [voxel, cell] : cells_) {
        for (const Surfel& s : cell.surfels) {
            cloud->points.push_back(s.position);
            cloud->normals.push_back(s.normal);
        }
    }
    cloud_ = std::move(cloud);
    ++version_;
}

std::vector<Surfel> SurfelMap::surfels() const {
    std::vector<Surfel> out;
    out.reserve(count_);
    for (const auto& [voxel, cell] : cells_) {
        out.insert(out.end(), cell.surfels.begin(), cell.surfels.end());
    }
    return out;
}

TriangleMesh SurfelMap::discsMesh(int segments) const {
    return maps_detail::surfelDiscs(surfels(), segments);
}

std::optional<TriangleMesh> SurfelMap::mesh() const {
    if (!config_.export_discs) return std::nullopt;
    return discsMesh();
}

void SurfelMap::writePly(const std::string& path) const {
    maps_detail::writeSurfelPly(path, surfels());
}

}  // namespace lidarmesh
