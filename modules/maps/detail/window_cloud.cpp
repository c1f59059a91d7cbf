#include "maps/detail/window_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/voxel_hash.hpp"

namespace lidarmesh::maps_detail {

std::shared_ptr<const WindowScan> WindowScan::from(const Scan& scan, const SE3& pose,
                                                   bool only_with_normals) {
    auto out = std::make_shared<WindowScan>();
    out->origin = pose * scan.origin;
    const bool normals = scan.hasNormals();
    out->points.reserve(scan.size());
    if (normals) out->normals.reserve(scan.size());
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (only_with_normals && !(normals && scan.normals[i].squaredNorm() > 0.0)) continue;
        out->points.push_back(pose * scan.points[i]);
        if (normals) out->normals.push_back(pose.rotation() * scan.normals[i]);
    }
    return out;
}

PointCloud windowCloud(const WindowSnapshot& scans, double voxel) {
    bool normals = true;
    std::size_t n = 0;
    for (const auto& s : scans) {
        n += s->points.size();
        normals = normals && s->normals.size() == s->points.size();
    }
    PointCloud cloud;
    if (voxel <= 0.0) {
        cloud.points.reserve(n);
        if (normals) cloud.normals.reserve(n);
        for (const auto& s : scans) {
            cloud.points.insert(cloud.points.end(), s->points.begin(), s->points.end());
            if (normals)
                cloud.normals.insert(cloud.normals.end(), s->normals.begin(), s->normals.end());
        }
        return cloud;
    }
    struct Cell {
        Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
        Eigen::Vector3d sum_n = Eigen::Vector3d::Zero();
        std::size_t count = 0;
        std::size_t order = 0;  // first arrival, for a deterministic output order
    };
    std::unordered_map<Voxel, Cell, VoxelHash> cells;
    cells.reserve(n / 4 + 1);
    for (const auto& s : scans) {
        for (std::size_t i = 0; i < s->points.size(); ++i) {
            Cell& c = cells[voxelOf(s->points[i], voxel)];
            if (c.count == 0) c.order = cells.size();
            c.sum_p += s->points[i];
            if (normals) c.sum_n += s->normals[i];
            ++c.count;
        }
    }
    std::vector<const Cell*> ordered;
    ordered.reserve(cells.size());
    for (const auto& [key, c] : cells) ordered.push_back(&c);
    std::sort(ordered.begin(), ordered.end(),
              [](const Cell* a, const Cell* b) { return a->order < b->order; });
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
