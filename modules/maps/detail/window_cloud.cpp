#include "maps/detail/window_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/voxel_hash.hpp"

namespace lidarmesh::maps_detail {

namespace {

// A voxel's sums, and when it was first seen (for a deterministic output order).
struct Cell {
    Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum_n = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    std::size_t order = 0;
};

// The cells in the order they were first seen.
std::vector<const Cell*> inOrder(const std::unordered_map<Voxel, Cell, VoxelHash>& cells) {
    std::vector<const Cell*> ordered;
    ordered.reserve(cells.size());
    for (const auto& [key, c] : cells) ordered.push_back(&c);
    std::sort(ordered.begin(), ordered.end(),
              [](const Cell* a, const Cell* b) { return a->order < b->order; });
    return ordered;
}

}  // namespace

std::shared_ptr<const WindowScan> WindowScan::from(const Scan& scan, const SE3& pose,
                                                   bool only_with_normals, double voxel) {
    auto out = std::make_shared<WindowScan>();
    out->origin = pose * scan.origin;
    const bool normals = scan.hasNormals();
    auto kept = [&](std::size_t i) {
        return !only_with_normals || (normals && scan.normals[i].squaredNorm() > 0.0);
    };
    if (voxel <= 0.0) {
        out->points.reserve(scan.size());
        if (normals) out->normal_sums.reserve(scan.size());
        for (std::size_t i = 0; i < scan.size(); ++i) {
            if (!kept(i)) continue;
            out->points.push_back((pose * scan.points[i] - out->origin).cast<float>());
            if (normals)
                out->normal_sums.push_back((pose.rotation() * scan.normals[i]).cast<float>());
        }
        return out;
    }
    std::unordered_map<Voxel, Cell, VoxelHash> cells;
    cells.reserve(scan.size() / 2 + 1);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!kept(i)) continue;
        const Eigen::Vector3d p = pose * scan.points[i];
        Cell& c = cells[voxelOf(p, voxel)];
        if (c.count == 0) c.order = cells.size();
        c.sum_p += p;
        if (normals) c.sum_n += pose.rotation() * scan.normals[i];
        ++c.count;
    }
    const std::vector<const Cell*> ordered = inOrder(cells);
    out->points.reserve(ordered.size());
    out->counts.reserve(ordered.size());
    if (normals) out->normal_sums.reserve(ordered.size());
    for (const Cell* c : ordered) {
        const Eigen::Vector3d mean = c->sum_p / static_cast<double>(c->count);
        out->points.push_back((mean - out->origin).cast<float>());
        out->counts.push_back(static_cast<std::uint32_t>(c->count));
        if (normals) out->normal_sums.push_back(c->sum_n.cast<float>());
    }
    return out;
}

PointCloud windowCloud(const WindowSnapshot& scans, double voxel) {
    bool normals = true;
    std::size_t n = 0;
    for (const auto& s : scans) {
        n += s->size();
        normals = normals && s->normal_sums.size() == s->size();
    }
    PointCloud cloud;
    if (voxel <= 0.0) {
        cloud.points.reserve(n);
        if (normals) cloud.normals.reserve(n);
        for (const auto& s : scans) {
            for (std::size_t i = 0; i < s->size(); ++i) {
                cloud.points.push_back(s->point(i));
                if (normals) cloud.normals.push_back(s->normal_sums[i].cast<double>().normalized());
            }
        }
        return cloud;
    }
    // Each scan's entries are its voxels' sums: adding them per voxel gives the window's sums.
    std::unordered_map<Voxel, Cell, VoxelHash> cells;
    cells.reserve(n / 4 + 1);
    for (const auto& s : scans) {
        for (std::size_t i = 0; i < s->size(); ++i) {
            const Eigen::Vector3d p = s->point(i);
            Cell& c = cells[voxelOf(p, voxel)];
            if (c.count == 0) c.order = cells.size();
            const std::uint32_t count = s->count(i);
            c.sum_p += static_cast<double>(count) * p;
            if (normals) c.sum_n += s->normal_sums[i].cast<double>();
            c.count += count;
        }
    }
    const std::vector<const Cell*> ordered = inOrder(cells);
    cloud.points.reserve(ordered.size());
    for (const Cell* c : ordered) {
        const Eigen::Vector3d nrm = normals ? Eigen::Vector3d(c->sum_n) : Eigen::Vector3d::Zero();
        const double len = nrm.norm();
        // Opposite normals in one voxel (the two faces of a thin wall) cancel: no usable normal.
        if (normals && len < 0.3 * static_cast<double>(c->count)) continue;
        cloud.points.push_back(c->sum_p / static_cast<double>(c->count));
        if (normals) cloud.normals.push_back(nrm / len);
    }
    return cloud;
}

std::vector<double> viewDistances(const std::vector<Eigen::Vector3d>& vertices,
                                  const WindowSnapshot& scans) {
    std::vector<double> out(vertices.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        for (const auto& s : scans) out[i] = std::min(out[i], (vertices[i] - s->origin).norm());
    }
    return out;
}

}  // namespace lidarmesh::maps_detail
