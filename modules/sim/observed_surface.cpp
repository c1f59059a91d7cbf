#include "sim/observed_surface.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

namespace lidarmesh::sim {

namespace {

// Sutherland-Hodgman: the part of a convex polygon inside the axis-aligned box [lo, hi].
std::vector<Eigen::Vector3d> clipToBox(std::vector<Eigen::Vector3d> poly, const Eigen::Vector3d& lo,
                                       const Eigen::Vector3d& hi) {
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

double polygonArea(const std::vector<Eigen::Vector3d>& poly) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < poly.size(); ++i) sum += poly[i].cross(poly[(i + 1) % poly.size()]);
    return 0.5 * sum.norm();
}

// The square lattice of pitch h in a triangle's plane, anchored at its first vertex: points
// v0 + (i + 1/2) h e1 + (j + 1/2) h e2, e1 along the first edge, e2 = n x e1.
class TriangleLattice {
public:
    TriangleLattice(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                    double h)
        : v0_(v0), v1_(v1), v2_(v2), h_(h) {
        const Eigen::Vector3d n = (v1 - v0).cross(v2 - v0);
        valid_ = n.norm() > 1e-12 && (v1 - v0).norm() > 1e-9;
        if (!valid_) return;
        e1_ = (v1 - v0).normalized();
        e2_ = n.normalized().cross(e1_);
        t1_ = toPlane(v1);
        t2_ = toPlane(v2);
        area2_ = t1_.x() * t2_.y() - t1_.y() * t2_.x();
    }
    bool valid() const { return valid_; }
    // The part of the triangle inside the box [lo, lo + size].
    std::vector<Eigen::Vector3d> clip(const Eigen::Vector3d& lo, double size) const {
        return clipToBox({v0_, v1_, v2_}, lo, lo + Eigen::Vector3d::Constant(size));
    }
    // Calls emit(p) for every lattice point of the triangle within the bounds of `part`.
    template <class Emit>
    void visit(const std::vector<Eigen::Vector3d>& part, Emit&& emit) const {
        Eigen::Vector2d lo = toPlane(part[0]), hi = lo;
        for (const auto& p : part) {
            lo = lo.cwiseMin(toPlane(p));
            hi = hi.cwiseMax(toPlane(p));
        }
        const auto i0 = static_cast<long>(std::ceil(lo.x() / h_ - 0.5));
        const auto i1 = static_cast<long>(std::floor(hi.x() / h_ - 0.5));
        const auto j0 = static_cast<long>(std::ceil(lo.y() / h_ - 0.5));
        const auto j1 = static_cast<long>(std::floor(hi.y() / h_ - 0.5));
        for (long i = i0; i <= i1; ++i) {
            for (long j = j0; j <= j1; ++j) {
                const Eigen::Vector2d q((i + 0.5) * h_, (j + 0.5) * h_);
                // Barycentric coordinates of q in (0, t1, t2).
                const double w1 = (q.x() * t2_.y() - q.y() * t2_.x()) / area2_;
                const double w2 = (t1_.x() * q.y() - t1_.y() * q.x()) / area2_;
                if (w1 < 0.0 || w2 < 0.0 || w1 + w2 > 1.0) continue;
                emit(Eigen::Vector3d(v0_ + q.x() * e1_ + q.y() * e2_));
            }
        }
    }

private:
    Eigen::Vector2d toPlane(const Eigen::Vector3d& p) const {
        return {(p - v0_).dot(e1_), (p - v0_).dot(e2_)};
    }
    Eigen::Vector3d v0_, v1_, v2_, e1_, e2_;
    Eigen::Vector2d t1_, t2_;
    double h_, area2_ = 0.0;
    bool valid_ = false;
};

constexpr std::size_t kRecentKeys = 1 << 14;  // per-frame cache of the cells already marked
constexpr std::size_t kChunk = 1 << 18;       // candidates tested for visibility at a time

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
    // Most hits of a frame fall in a cell that an earlier hit of the same frame has already
    // marked; a small direct-mapped cache of recent keys skips the map for those.
    std::vector<Key> recent(kRecentKeys, Key{0, 0, 0, -1});
    const KeyHash hash;
    for (const SurfaceHit& h : hits) {
        const Key key = keyOf(h.point, h.triangle);
        Key& slot = recent[hash(key) % kRecentKeys];
        if (slot == key) continue;
        slot = key;
        Cell& cell = cells_[key];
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
    auto latticeOf = [&](const Key& key) {
        const auto& t = mesh.triangles[key.triangle];
        return TriangleLattice(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]],
                               spacing);
    };
    auto cornerOf = [&](const Key& key) -> Eigen::Vector3d {
        return Eigen::Vector3d(key.x, key.y, key.z) * cell_size_;
    };

    // The observed area bounds the number of points: reserve once (fresh memory is slow).
    double area = 0.0;
    for (const auto& [key, cell] : cells) {
        const TriangleLattice lattice = latticeOf(key);
        if (lattice.valid()) area += polygonArea(lattice.clip(cornerOf(key), cell_size_));
    }
    const auto expected = static_cast<std::size_t>(1.05 * area / (spacing * spacing)) + 1024;
    GroundTruthCloud cloud;
    cloud.points.reserve(expected);
    cloud.normals.reserve(expected);
    cloud.triangles.reserve(expected);

    // Candidates, a chunk at a time: their cell, and the ray buffers of the visibility test.
    std::vector<Eigen::Vector3d> points, origins, directions;
    std::vector<std::size_t> cell_of, pending, still;
    std::vector<RayHit> hits;
    std::vector<std::uint8_t> visible;
    const double margin = 0.01;  // m: an occluder must be this far in front of the point

    auto testChunk = [&]() {
        visible.assign(points.size(), 0);
        pending.resize(points.size());
        for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
        // Try each remembered origin of a candidate's cell in turn.
        for (int round = 0; round < kOrigins && !pending.empty(); ++round) {
            origins.clear();
            directions.clear();
            still.clear();
            std::vector<std::size_t> cast;
            for (const std::size_t i : pending) {
                const Cell& cell = *cells[cell_of[i]].second;
                if (round >= cell.count) continue;  // no origin left to try
                const Eigen::Vector3d d = points[i] - cell.origins[round];
                if (d.norm() > max_range || d.norm() < margin) {
                    still.push_back(i);
                    continue;
                }
                cast.push_back(i);
                origins.push_back(cell.origins[round]);
                directions.push_back(d);
            }
            scene.intersect(origins, directions, 0.0, 1.0, hits);
            for (std::size_t r = 0; r < cast.size(); ++r) {
                const double length = directions[r].norm();
                if (!hits[r].hit() || hits[r].t * length >= length - margin) {
                    visible[cast[r]] = 1;
                } else {
                    still.push_back(cast[r]);
                }
            }
            std::swap(pending, still);
        }
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (!visible[i]) continue;
            const Key& key = cells[cell_of[i]].first;
            const auto& t = mesh.triangles[key.triangle];
            cloud.points.push_back(points[i]);
            cloud.normals.push_back((mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                        .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                                        .normalized());
            cloud.triangles.push_back(key.triangle);
        }
        points.clear();
        cell_of.clear();
    };

    for (std::size_t c = 0; c < cells.size(); ++c) {
        const Key& key = cells[c].first;
        const TriangleLattice lattice = latticeOf(key);
        if (!lattice.valid()) continue;
        const std::vector<Eigen::Vector3d> part = lattice.clip(cornerOf(key), cell_size_);
        if (part.size() < 3) continue;
        lattice.visit(part, [&](const Eigen::Vector3d& p) {
            // Each lattice point belongs to exactly one cell: the one it lies in.
            if (!(keyOf(p, key.triangle) == key)) return;
            points.push_back(p);
            cell_of.push_back(c);
        });
        if (points.size() >= kChunk) testChunk();
    }
    testChunk();
    return cloud;
}

}  // namespace lidarmesh::sim
