#include "fusion/detail/surface_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/radix_sort.hpp"

namespace lidarmesh::fusion_detail {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0.0)) return a;  // degenerate triangle
    const double v = vb / denom, w = vc / denom;
    return a + v * ab + w * ac;
}

Eigen::Vector3i SurfaceIndex::cellOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)),
                           static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
}

SurfaceIndex::SurfaceIndex(const TriangleMesh& mesh, const std::vector<int>& ids, double distance,
                           const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell)
    : mesh_(mesh), distance_(distance), cell_(cell > 0.0 ? cell : std::max(2.0 * distance, 0.5)) {
    box_lo_ = cellOf(lo);
    const Eigen::Vector3i box_hi = cellOf(hi);
    box_size_ = (box_hi - box_lo_).array() + 1;
    ids_ = ids;
    spheres_.resize(ids.size());
    // (cell key, slot) for every cell a triangle is filed under, then sorted by cell.
    std::vector<std::pair<std::uint64_t, int>> filed;
    filed.reserve(2 * ids.size());
    for (std::size_t slot = 0; slot < ids.size(); ++slot) {
        const int id = ids[slot];
        const auto& t = mesh.triangles[id];
        const Eigen::Vector3d centre =
            (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
        double radius = 0.0;
        for (int k = 0; k < 3; ++k) radius = std::max(radius, (mesh.vertices[t[k]] - centre).norm());
        spheres_[slot] << centre, radius;
        Eigen::Vector3d t_lo = mesh.vertices[t[0]], t_hi = t_lo;
        for (int k = 1; k < 3; ++k) {
            t_lo = t_lo.cwiseMin(mesh.vertices[t[k]]);
            t_hi = t_hi.cwiseMax(mesh.vertices[t[k]]);
        }
        const Eigen::Vector3i a = cellOf(t_lo.array() - distance).cwiseMax(box_lo_) - box_lo_;
        const Eigen::Vector3i b = cellOf(t_hi.array() + distance).cwiseMin(box_hi) - box_lo_;
        for (int x = a.x(); x <= b.x(); ++x) {
            for (int y = a.y(); y <= b.y(); ++y) {
                for (int z = a.z(); z <= b.z(); ++z) {
                    filed.emplace_back(keyOf({x, y, z}), static_cast<int>(slot));
                }
            }
        }
    }
    // Slots stay in order within a cell (the sort is stable), as the lists had them.
    radixSort(filed, [](const std::pair<std::uint64_t, int>& p) { return p.first; });
    slots_.reserve(filed.size());
    for (std::size_t i = 0; i < filed.size(); ++i) {
        if (i == 0 || filed[i].first != filed[i - 1].first) {
            cell_keys_.push_back(filed[i].first);
            cell_start_.push_back(static_cast<std::uint32_t>(i));
        }
        slots_.push_back(filed[i].second);
    }
    cell_start_.push_back(static_cast<std::uint32_t>(filed.size()));
}

std::uint64_t SurfaceIndex::keyOf(const Eigen::Vector3i& c) const {
    return (static_cast<std::uint64_t>(c.x()) * static_cast<std::uint64_t>(box_size_.y()) +
            static_cast<std::uint64_t>(c.y())) *
               static_cast<std::uint64_t>(box_size_.z()) +
           static_cast<std::uint64_t>(c.z());
}

std::pair<const int*, const int*> SurfaceIndex::cellSlots(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cellOf(p) - box_lo_;
    if ((c.array() < 0).any() || (c.array() >= box_size_.array()).any()) return {nullptr, nullptr};
    const std::uint64_t key = keyOf(c);
    const auto it = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), key);
    if (it == cell_keys_.end() || *it != key) return {nullptr, nullptr};
    const std::size_t k = static_cast<std::size_t>(it - cell_keys_.begin());
    return {slots_.data() + cell_start_[k], slots_.data() + cell_start_[k + 1]};
}

void SurfaceIndex::forEachNear(const Eigen::Vector3d& p,
                               const std::function<void(int)>& visit) const {
    const auto [first, last] = cellSlots(p);
    const double d2 = distance_ * distance_;
    for (const int* s = first; s != last; ++s) {
        const int slot = *s;
        const int id = ids_[slot];
        const auto& t = mesh_.triangles[id];
        const Eigen::Vector3d q = closestPointOnTriangle(
            p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
        if ((q - p).squaredNorm() <= d2) visit(id);
    }
}

double SurfaceIndex::nearestSquaredDistance(const Eigen::Vector3d& p, double good_enough) const {
    const double limit = distance_ * distance_;
    double best = std::numeric_limits<double>::infinity();
    const auto [first, last] = cellSlots(p);
    for (const int* s = first; s != last; ++s) {
        const int slot = *s;
        // The sphere's distance bounds the triangle's from below: skip what cannot be nearer.
        const Eigen::Vector4d& sphere = spheres_[slot];
        const double gap = (p - sphere.head<3>()).norm() - sphere[3];
        if (gap > 0.0 && gap * gap >= std::min(best, limit)) continue;
        const auto& t = mesh_.triangles[ids_[slot]];
        const Eigen::Vector3d q = closestPointOnTriangle(
            p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
        best = std::min(best, (q - p).squaredNorm());
        if (best <= good_enough) return best;
    }
    return best <= limit ? best : std::numeric_limits<double>::infinity();
}

int SurfaceIndex::nearest(const Eigen::Vector3d& p, const Eigen::Vector3d& normal, double min_cos,
                          double max_lateral) const {
    const auto [first, last] = cellSlots(p);
    double best = distance_ * distance_;
    int best_id = -1;
    for (const int* s = first; s != last; ++s) {
        const int slot = *s;
        const int id = ids_[slot];
        if (mesh_.triangle_normals[id].dot(normal) < min_cos) continue;
        const auto& t = mesh_.triangles[id];
        const Eigen::Vector3d q = closestPointOnTriangle(
            p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
        const Eigen::Vector3d offset = p - q;
        const double d2 = offset.squaredNorm();
        const double along = offset.dot(mesh_.triangle_normals[id]);
        if (d2 - along * along > max_lateral * max_lateral) continue;
        if (d2 <= best) {
            best = d2;
            best_id = id;
        }
    }
    return best_id;
}

}  // namespace lidarmesh::fusion_detail
