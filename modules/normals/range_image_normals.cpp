#include "normals/range_image_normals.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/scan_filters.hpp"

namespace lidarmesh {

void RangeImageNormals::Config::validate(const ConfigNode& node) const {
    require(width > 1, node, "width", "> 1", width);
    require(height > 1, node, "height", "> 1", height);
    require(fov_up > fov_down, node, "fov_up", "greater than fov_down", fov_up);
    require(max_range > 0.0, node, "max_range", "> 0", max_range);
    require(max_gap > 0.0, node, "max_gap", "> 0", max_gap);
}

RangeImageNormals::Projection RangeImageNormals::project(const Scan& scan) const {
    const int W = config_.width;
    const int H = config_.height;
    const double up = config_.fov_up * M_PI / 180.0;
    const double fov = (config_.fov_up - config_.fov_down) * M_PI / 180.0;
    Projection p;
    p.pixel_of.assign(scan.size(), -1);
    p.winner.assign(static_cast<std::size_t>(W) * H, -1);
    p.range.resize(scan.size());
    // The spherical projection in parallel (its trigonometry is most of the cost), then the
    // winner of each pixel in point order, so the result does not depend on the schedule.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scan.size(), 4096), [&](const auto& b) {
        for (std::size_t i = b.begin(); i != b.end(); ++i) {
            const Eigen::Vector3d d = scan.points[i] - scan.origin;
            const double r = d.norm();
            p.range[i] = r;
            if (r <= 0.0 || r > config_.max_range) continue;
            const double yaw = std::atan2(d.y(), d.x());
            const double pitch = std::asin(d.z() / r);
            const int u = static_cast<int>(std::floor(0.5 * (1.0 - yaw / M_PI) * W)) % W;
            const int v = static_cast<int>(std::floor((up - pitch) / fov * H));
            if (v < 0 || v >= H) continue;
            p.pixel_of[i] = v * W + u;
        }
    });
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const int pix = p.pixel_of[i];
        if (pix < 0) continue;
        int& w = p.winner[static_cast<std::size_t>(pix)];
        if (w < 0 || p.range[i] < p.range[static_cast<std::size_t>(w)]) w = static_cast<int>(i);
    }
    return p;
}

Scan RangeImageNormals::vertexMap(const Scan& scan, const std::vector<int>& winner) const {
    std::vector<std::size_t> keep;
    std::vector<int> pixels;
    for (std::size_t pix = 0; pix < winner.size(); ++pix) {
        if (winner[pix] < 0) continue;
        keep.push_back(static_cast<std::size_t>(winner[pix]));
        pixels.push_back(static_cast<int>(pix));
    }
    Scan vertices = selectPoints(scan, keep);
    vertices.pixels = std::move(pixels);
    vertices.width = config_.width;
    vertices.height = config_.height;
    return vertices;
}

RangeImageNormals::Projection RangeImageNormals::fillNormals(Scan& scan) const {
    const int W = config_.width;
    const int H = config_.height;
    Projection proj = project(scan);
    const std::vector<int>& winner = proj.winner;
    const std::vector<double>& range = proj.range;

    // Normal of each pixel from its right (wrapping) and lower neighbours.
    std::vector<Eigen::Vector3d> pixel_normal(winner.size(), Eigen::Vector3d::Zero());
    tbb::parallel_for(0, H - 1, [&](int v) {
        for (int u = 0; u < W; ++u) {
            const int c = winner[v * W + u];
            const int r = winner[v * W + (u + 1) % W];
            const int d = winner[(v + 1) * W + u];
            if (c < 0 || r < 0 || d < 0) continue;
            const Eigen::Vector3d& p = scan.points[c];
            const Eigen::Vector3d dr = scan.points[r] - p;
            const Eigen::Vector3d dd = scan.points[d] - p;
            const double gap = config_.max_gap * range[c];
            if (dr.norm() > gap || dd.norm() > gap) continue;
            Eigen::Vector3d n = dr.cross(dd);
            const double len = n.norm();
            if (len <= std::numeric_limits<double>::epsilon()) continue;
            n /= len;
            if (n.dot(p - scan.origin) > 0.0) n = -n;  // towards the sensor
            pixel_normal[v * W + u] = n;
        }
    });

    // Each point takes its pixel's normal when it lies on the winner's surface.
    scan.normals.assign(scan.size(), Eigen::Vector3d::Zero());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scan.size(), 4096), [&](const auto& b) {
        for (std::size_t i = b.begin(); i != b.end(); ++i) {
            const int pix = proj.pixel_of[i];
            if (pix < 0) continue;
            const int w = winner[pix];
            if ((scan.points[i] - scan.points[w]).norm() <= config_.max_gap * range[w]) {
                scan.normals[i] = pixel_normal[pix];
            }
        }
    });
    return proj;
}

void RangeImageNormals::compute(Scan& scan) const {
    const Projection proj = fillNormals(scan);
    if (config_.vertex_map == "scan") scan = vertexMap(scan, proj.winner);
}

std::optional<Scan> RangeImageNormals::computeWithSource(Scan& scan) const {
    const Projection proj = fillNormals(scan);
    if (config_.vertex_map == "registration") return vertexMap(scan, proj.winner);
    if (config_.vertex_map == "scan") scan = vertexMap(scan, proj.winner);
    return std::nullopt;
}

}  // namespace lidarmesh
