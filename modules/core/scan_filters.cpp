#include "core/scan_filters.hpp"

#include <tuple>
#include <vector>

#include "core/voxel_table.hpp"

namespace lidarmesh {

Scan selectPoints(const Scan& scan, const std::vector<std::size_t>& keep) {
    Scan out;
    out.origin = scan.origin;
    out.stamp = scan.stamp;
    out.width = scan.width;
    out.height = scan.height;
    auto pick = [&](const auto& from, auto& to) {
        if (from.size() != scan.size()) return;
        to.reserve(keep.size());
        for (const std::size_t i : keep) to.push_back(from[i]);
    };
    pick(scan.points, out.points);
    pick(scan.normals, out.normals);
    pick(scan.times, out.times);
    pick(scan.intensities, out.intensities);
    pick(scan.pixels, out.pixels);
    return out;
}

Scan cropRange(const Scan& scan, double min_range, double max_range) {
    std::vector<std::size_t> keep;
    keep.reserve(scan.size());
    const double lo = min_range * min_range, hi = max_range * max_range;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double r2 = (scan.points[i] - scan.origin).squaredNorm();
        if (r2 >= lo && r2 <= hi) keep.push_back(i);
    }
    return selectPoints(scan, keep);
}

Scan voxelDownsample(const Scan& scan, double voxel) {
    if (voxel <= 0.0) return scan;
    // The first point of each voxel keeps its per-point data; its position (and normal)
    // becomes the mean over the voxel, which averages the range noise away.
    VoxelTable slot(scan.size() / 4);
    const double inverse = 1.0 / voxel;
    std::vector<std::size_t> keep;
    std::vector<Eigen::Vector3d> sum, normal_sum;
    std::vector<int> count;
    const bool normals = scan.hasNormals();
    // Consecutive points of a sweep often share a voxel: the last one is kept at hand, which
    // saves a table probe for about half the points of a scan.
    Voxel last_voxel(0, 0, 0);
    std::uint32_t last = VoxelTable::kNone;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const Voxel v = voxelOfScaled(scan.points[i], inverse);
        bool inserted = false;
        std::uint32_t k = last;
        if (last == VoxelTable::kNone || v != last_voxel) {
            std::tie(k, inserted) = slot.insert(v, static_cast<std::uint32_t>(keep.size()));
            last_voxel = v;
            last = k;
        }
        if (inserted) {
            keep.push_back(i);
            sum.push_back(Eigen::Vector3d::Zero());
            normal_sum.push_back(Eigen::Vector3d::Zero());
            count.push_back(0);
        }
        sum[k] += scan.points[i];
        if (normals) normal_sum[k] += scan.normals[i];
        ++count[k];
    }
    Scan out = selectPoints(scan, keep);
    for (std::size_t k = 0; k < keep.size(); ++k) {
        out.points[k] = sum[k] / count[k];
        if (normals) {
            const double len = normal_sum[k].norm();
            out.normals[k] =
                len > 0.0 ? Eigen::Vector3d(normal_sum[k] / len) : Eigen::Vector3d::Zero();
        }
    }
    return out;
}

}  // namespace lidarmesh
