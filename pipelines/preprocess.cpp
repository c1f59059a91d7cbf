#include "pipelines/preprocess.hpp"

#include <unordered_set>
#include <vector>

#include "association/voxel_hash.hpp"

namespace lidarmesh {

namespace {
Scan select(const Scan& scan, const std::vector<std::size_t>& keep) {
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
}  // namespace

Scan cropRange(const Scan& scan, double min_range, double max_range) {
    std::vector<std::size_t> keep;
    keep.reserve(scan.size());
    const double lo = min_range * min_range, hi = max_range * max_range;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double r2 = (scan.points[i] - scan.origin).squaredNorm();
        if (r2 >= lo && r2 <= hi) keep.push_back(i);
    }
    return select(scan, keep);
}

Scan voxelDownsample(const Scan& scan, double voxel) {
    if (voxel <= 0.0) return scan;
    std::unordered_set<Voxel, VoxelHash> seen;
    seen.reserve(scan.size());
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (seen.insert(voxelOf(scan.points[i], voxel)).second) keep.push_back(i);
    }
    return select(scan, keep);
}

}  // namespace lidarmesh
