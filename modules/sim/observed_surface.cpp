#include "sim/observed_surface.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

namespace lidarmesh::sim {

namespace {

// A point to sample and the cell it belongs to.
struct Candidate {
    Eigen::Vector3d point;
    std::size_t cell;
};

// Sutherland-Hodgman: the part of a convex polygon inside the axis-aligned box [lo, hi].
std::vector<Eigen::Vector3d> clipToBox(std::vector<Eigen::Vector3d> poly,
                                       const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    for (int axis = 0; axis < 3 && !poly.empty(); ++axis) {
        for (const int side : {-1, 1}) {
            // Inside: side * (p[axis] - bound) <= 0.
            const double bound = side < 0 ? lo[axis] : hi[axis];
            auto inside = [&](const Eigen::Vector3d& p) { return side * (p[axis] - bound) <= 0.0; };
            std::vector<Eigen::Vector3d> out;
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const Eigen::Vector3d& a = poly[i];
                const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
                const bool ia = inside(a), ib = inside(b);
                if (ia) out.push_back(a);
                if (ia != ib) {
                    const double f = (bound - a[axis]) / (b[axis] - a[axis]);
                    out.push_back(a + f * (b - a));
                }
            }
            poly = std::move(out);
            if (poly.empty()) break;
        }
    }
    return poly;
}

}  // namespace

bool ObservedSurface::Key::operator<(const Key& o) const {
    return std::tie(triangle, x, y, z) < std::tie(o.triangle, o.x, o.y, o.z);
}

std::size_t ObservedSurface::KeyHash::operator()(const Key& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.triangle);
    for (const std::int32_t c : {k.x, k.y, k.z}) {
        h = (h ^ static_cast<std::uint32_t>(c)) * 0x100000001B3ull;  // FNV-1a style mixing
        h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
}

ObservedSurface::ObservedSurface(double cell_size) : cell_size_(cell_size) {}

ObservedSurface::Key ObservedSurface::keyOf(const Eigen::Vector3d& p, int triangle) const {
    return {static_cast<std::int32_t>(std::floor(p.x() / cell_size_)),
            static_cast<std::int32_t>(std::floor(p.y() / cell_size_)),
            static_cast<std::int32_t>(std::floor(p.z() / cell_size_)), triangle};
}

void ObservedSurface::add(const std::vector<SurfaceHit>& hits, int frame) {
    for (const SurfaceHit& h : hits) {
        Cell& cell = cells_[keyOf(h.point, h.triangle)];
        if (cell.last_frame == frame || cell.count == kOrigins) continue;
        cell.origins[cell.count++] = h.origin;
        cell.last_frame = frame;
    }
}

GroundTruthCloud ObservedSurface::sample(const TriangleMesh& mesh, const EmbreeScene& scene,
                                         double spacing, double max_range) const {
    std::vector<std::pair<Key, const Cell*>> cells;
    cells.reserve(cells_.size());
    for (const auto& [key, cell] : cells_) cells.emplace_back(key, &cell);
    std::sort(cells.begin(), cells.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });

    // Lattice points of each marked (cell, triangle), in parallel, kept in cell order.
    std::vector<std::vector<Candidate>> per_cell(cells.size());
    tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t c) {
        const Key& key = cells[c].first;
        const auto& tri = mesh.triangles[key.triangle];
        const Eigen::Vector3d v0 = mesh.vertices[tri[0]], v1 = mesh.vertices[tri[1]],
                              v2 = mesh.vertices[tri[2]];
        const Eigen::Vector3d normal = (v1 - v0).cross(v2 - v0);
        if (normal.norm() < 1e-12 || (v1 - v0).norm() < 1e-9) return;
        const Eigen::Vector3d e1 = (v1 - v0).normalized();
        const Eigen::Vector3d e2 = normal.normalized().cross(e1);
        const Eigen::Vector3d lo = Eigen::Vector3d(key.x, key.y, key.z) * cell_size_;
        const std::vector<Eigen::Vector3d> clipped =
            clipToBox({v0, v1, v2}, lo, lo + Eigen::Vector3d::Constant(cell_size_));
        if (clipped.size() < 3) return;
        // The triangle and the clipped part in lattice coordinates (a, b).
        auto toPlane = [&](const Eigen::Vector3d& p) {
            return Eigen::Vector2d((p - v0).dot(e1), (p - v0).dot(e2));
        };
        Eigen::Vector2d pmin = toPlane(clipped[0]), pmax = pmin;
        for (const auto& p : clipped) {
            pmin = pmin.cwiseMin(toPlane(p));
            pmax = pmax.cwiseMax(toPlane(p));
        }
        const Eigen::Vector2d t1 = toPlane(v1), t2 = toPlane(v2);
        const double area2 = t1.x() * t2.y() - t1.y() * t2.x();
        const auto i0 = static_cast<long>(std::ceil(pmin.x() / spacing - 0.5));
        const auto i1 = static_cast<long>(std::floor(pmax.x() / spacing - 0.5));
        const auto j0 = static_cast<long>(std::ceil(pmin.y() / spacing - 0.5));
        const auto j1 = static_cast<long>(std::floor(pmax.y() / spacing - 0.5));
        for (long i = i0; i <= i1; ++i) {
            for (long j = j0; j <= j1; ++j) {
                const Eigen::Vector2d q((i + 0.5) * spacing, (j + 0.5) * spacing);
                // Barycentric coordinates of q in (0, t1, t2).
                const double w1 = (q.x() * t2.y() - q.y() * t2.x()) / area2;
                const double w2 = (t1.x() * q.y() - t1.y() * q.x()) / area2;
                if (w1 < 0.0 || w2 < 0.0 || w1 + w2 > 1.0) continue;
                const Eigen::Vector3d p = v0 + q.x() * e1 + q.y() * e2;
                // Each lattice point belongs to exactly one cell: the one it lies in.
                if (!(keyOf(p, key.triangle) == key)) continue;
                per_cell[c].push_back({p, c});
            }
        }
    });
    std::vector<Candidate> candidates;
    for (auto& v : per_cell) candidates.insert(candidates.end(), v.begin(), v.end());
    per_cell.clear();

    // Visibility: try each remembered origin of a candidate's cell in turn.
    std::vector<char> visible(candidates.size(), 0);
    std::vector<std::size_t> pending(candidates.size());
    for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
    const double margin = 0.01;  // m: an occluder must be this far in front of the point
    for (int round = 0; round < kOrigins && !pending.empty(); ++round) {
        std::vector<std::size_t> rays, still;
        std::vector<Eigen::Vector3d> origins, directions;
        for (const std::size_t i : pending) {
            const Cell& cell = *cells[candidates[i].cell].second;
            if (round >= cell.count) continue;  // no origin left to try
            const Eigen::Vector3d d = candidates[i].point - cell.origins[round];
            if (d.norm() > max_range || d.norm() < margin) {
                still.push_back(i);
                continue;
            }
            rays.push_back(i);
            origins.push_back(cell.origins[round]);
            directions.push_back(d);
        }
        std::vector<RayHit> hits;
        scene.intersect(origins, directions, 0.0, 1.0, hits);
        for (std::size_t r = 0; r < rays.size(); ++r) {
            const double length = directions[r].norm();
            if (!hits[r].hit() || hits[r].t * length >= length - margin) {
                visible[rays[r]] = 1;
            } else {
                still.push_back(rays[r]);
            }
        }
        pending = std::move(still);
    }

    GroundTruthCloud cloud;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (!visible[i]) continue;
        const int triangle = cells[candidates[i].cell].first.triangle;
        const auto& tri = mesh.triangles[triangle];
        const Eigen::Vector3d n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                      .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                                      .normalized();
        cloud.points.push_back(candidates[i].point);
        cloud.normals.push_back(n);
        cloud.triangles.push_back(triangle);
    }
    return cloud;
}

}  // namespace lidarmesh::sim
