#include "sim/road_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "sim/units.hpp"

namespace lidarmesh::sim {

RoadPath::RoadPath(std::vector<Eigen::Vector3d> points, bool closed)
    : points_(std::move(points)), closed_(closed) {
    if (points_.size() < 2) throw ConfigError("a road path needs at least 2 points");
    if (closed_) points_.push_back(points_.front());
    cumulative_.assign(points_.size(), 0.0);
    for (std::size_t i = 1; i < points_.size(); ++i) {
        cumulative_[i] = cumulative_[i - 1] + (points_[i] - points_[i - 1]).norm();
    }
    if (!(length() > 0.0)) throw ConfigError("a road path must have a positive length");
}

RoadPath RoadPath::roundedLoop(const std::vector<Eigen::Vector2d>& corners, double offset,
                               double radius, double spacing) {
    const std::size_t n = corners.size();
    if (n < 3) throw ConfigError("a road loop needs at least 3 corners");
    auto rightOf = [](const Eigen::Vector2d& d) { return Eigen::Vector2d(d.y(), -d.x()); };
    // Offset every edge to its right; consecutive offset edges meet at
    // v + offset (n_in + n_out) / (1 + n_in . n_out).
    std::vector<Eigen::Vector2d> shifted(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d in = (corners[i] - corners[(i + n - 1) % n]).normalized();
        const Eigen::Vector2d out = (corners[(i + 1) % n] - corners[i]).normalized();
        const Eigen::Vector2d n_in = rightOf(in), n_out = rightOf(out);
        shifted[i] = corners[i] + offset * (n_in + n_out) / (1.0 + n_in.dot(n_out));
    }
    // Round each corner: the arc is tangent to both edges, radius * tan(turn / 2) from it.
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d prev = shifted[(i + n - 1) % n], here = shifted[i],
                              next = shifted[(i + 1) % n];
        const Eigen::Vector2d in = (here - prev).normalized(), out = (next - here).normalized();
        const double cross = in.x() * out.y() - in.y() * out.x();
        const double turn = std::atan2(cross, in.dot(out));  // > 0: left turn
        const double cut = radius * std::tan(0.5 * std::abs(turn));
        const double edge_in = (here - prev).norm(), edge_out = (next - here).norm();
        if (2.0 * cut > std::min(edge_in, edge_out)) {
            throw ConfigError("road loop: corner radius " + std::to_string(radius) +
                              " m does not fit an edge of " +
                              std::to_string(std::min(edge_in, edge_out)) + " m");
        }
        const Eigen::Vector2d a = here - cut * in;  // arc start
        const Eigen::Vector2d centre = a + (turn > 0 ? -1.0 : 1.0) * rightOf(in) * radius;
        // Straight from the last point to the arc start.
        if (!points.empty()) {
            const Eigen::Vector2d last = points.back().head<2>();
            const double d = (a - last).norm();
            const int steps = std::max(1, static_cast<int>(std::ceil(d / spacing)));
            for (int k = 1; k < steps; ++k) {
                const Eigen::Vector2d p = last + (a - last) * (static_cast<double>(k) / steps);
                points.emplace_back(p.x(), p.y(), 0.0);
            }
        }
        const double a0 = std::atan2(a.y() - centre.y(), a.x() - centre.x());
        const int arc_steps =
            std::max(2, static_cast<int>(std::ceil(std::abs(turn) * radius / spacing)));
        for (int k = 0; k <= arc_steps; ++k) {
            const double ang = a0 + turn * static_cast<double>(k) / arc_steps;
            points.emplace_back(centre.x() + radius * std::cos(ang),
                                centre.y() + radius * std::sin(ang), 0.0);
        }
    }
    // Close: straight from the last arc's end to the first arc's start.
    const Eigen::Vector2d last = points.back().head<2>(), first = points.front().head<2>();
    const int steps = std::max(1, static_cast<int>(std::ceil((first - last).norm() / spacing)));
    for (int k = 1; k < steps; ++k) {
        const Eigen::Vector2d p = last + (first - last) * (static_cast<double>(k) / steps);
        points.emplace_back(p.x(), p.y(), 0.0);
    }
    return RoadPath(std::move(points), true);
}

double RoadPath::wrap(double s) const {
    const double L = length();
    if (closed_) {
        s = std::fmod(s, L);
        return s < 0.0 ? s + L : s;
    }
    return std::clamp(s, 0.0, L);
}

std::size_t RoadPath::segmentAt(double s) const {
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    const auto i =
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin() - 1, 0));
    return std::min(i, points_.size() - 2);
}

Eigen::Vector3d RoadPath::position(double s) const {
    s = wrap(s);
    const std::size_t i = segmentAt(s);
    const double len = cumulative_[i + 1] - cumulative_[i];
    const double f = len > 0.0 ? (s - cumulative_[i]) / len : 0.0;
    return points_[i] + f * (points_[i + 1] - points_[i]);
}

Eigen::Vector3d RoadPath::tangent(double s) const {
    // The chord over +-0.5 m is smooth across polyline vertices.
    const double h = 0.5;
    const double a = closed_ ? s - h : std::clamp(s - h, 0.0, length() - 2 * h);
    const Eigen::Vector3d d = position(a + 2 * h) - position(a);
    return d.normalized();
}

Eigen::Vector3d RoadPath::left(double s) const {
    const Eigen::Vector3d t = tangent(s);
    return Eigen::Vector3d(-t.y(), t.x(), 0.0).normalized();
}

double RoadPath::heading(double s) const {
    const Eigen::Vector3d t = tangent(s);
    return std::atan2(t.y(), t.x());
}

double RoadPath::curvature(double s, double window) const {
    const double half = 0.5 * std::max(window, 1.0);
    double a = s - half, b = s + half;
    if (!closed_) {
        a = std::max(a, 0.5);
        b = std::min(b, length() - 0.5);
        if (b <= a) return 0.0;
    }
    double turn = heading(b) - heading(a);
    turn = std::remainder(turn, 2.0 * kPi);
    return turn / (b - a);
}

}  // namespace lidarmesh::sim
