#include "core/voxel_hash_map.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace lidarmesh {

namespace {

// The 27 neighbour offsets, the query's own voxel first, then faces, edges and corners: the
// nearest voxels first, so the best distance shrinks early and more boxes are skipped.
std::array<Voxel, 27> neighbourOffsets() {
    std::array<Voxel, 27> offsets;
    std::size_t k = 0;
    for (int order = 0; order <= 3; ++order) {
        for (int x = -1; x <= 1; ++x) {
            for (int y = -1; y <= 1; ++y) {
                for (int z = -1; z <= 1; ++z) {
                    if (std::abs(x) + std::abs(y) + std::abs(z) == order) offsets[k++] = {x, y, z};
                }
            }
        }
    }
    return offsets;
}

const std::array<Voxel, 27> kOffsets = neighbourOffsets();

}  // namespace

VoxelHashMap::VoxelHashMap(double voxel_size, int max_points_per_voxel)
    : voxel_size_(voxel_size), capacity_(static_cast<std::size_t>(max_points_per_voxel)) {}

void VoxelHashMap::insert(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& normals) {
    if (points.empty()) return;
    if (!decided_) {
        with_normals_ = normals.size() == points.size();
        decided_ = true;
    }
    const bool given = normals.size() == points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3d& p = points[i];
        const Voxel v = voxelOf(p, voxel_size_);
        const auto [c, inserted] = table_.insert(v, static_cast<std::uint32_t>(cells_.size()));
        if (inserted) {
            cells_.push_back({v, 0});
            offsets_.resize(cells_.size() * capacity_);
            if (with_normals_) normals_.resize(cells_.size() * capacity_);
        }
        Cell& cell = cells_[c];
        if (cell.count >= capacity_) continue;
        const std::size_t k = c * capacity_ + cell.count++;
        offsets_[k] = (p - corner(v)).cast<float>();
        if (with_normals_) {
            normals_[k] = given ? normals[i].cast<float>() : Eigen::Vector3f::Zero();
        }
        ++num_points_;
    }
}

void VoxelHashMap::removeCell(std::size_t c) {
    num_points_ -= cells_[c].count;
    table_.erase(cells_[c].voxel);
    const std::size_t last = cells_.size() - 1;
    if (c != last) {
        cells_[c] = cells_[last];
        std::copy_n(offsets_.begin() + last * capacity_, capacity_,
                    offsets_.begin() + c * capacity_);
        if (with_normals_) {
            std::copy_n(normals_.begin() + last * capacity_, capacity_,
                        normals_.begin() + c * capacity_);
        }
        table_.assign(cells_[c].voxel, static_cast<std::uint32_t>(c));
    }
    cells_.pop_back();
    offsets_.resize(cells_.size() * capacity_);
    if (with_normals_) normals_.resize(cells_.size() * capacity_);
}

void VoxelHashMap::removeFartherThan(const Eigen::Vector3d& centre, double radius) {
    const double r2 = radius * radius;
    for (std::size_t c = cells_.size(); c-- > 0;) {
        const Eigen::Vector3d first =
            corner(cells_[c].voxel) + offsets_[c * capacity_].cast<double>();
        if ((first - centre).squaredNorm() > r2) removeCell(c);
    }
}

bool VoxelHashMap::nearest(const Eigen::Vector3d& q, double max_distance, Neighbor& out) const {
    const Voxel centre = voxelOf(q, voxel_size_);
    const Eigen::Vector3d rel = q - corner(centre);  // in [0, voxel)^3
    const Eigen::Vector3d rel_far = Eigen::Vector3d::Constant(voxel_size_) - rel;
    double best = max_distance * max_distance;
    std::size_t best_k = 0;
    bool found = false;
    for (const Voxel& d : kOffsets) {
        // Squared distance from q to the neighbour's box: a lower bound for its points.
        double bound = 0.0;
        for (int a = 0; a < 3; ++a) {
            const double gap = d[a] < 0 ? rel[a] : (d[a] > 0 ? rel_far[a] : 0.0);
            bound += gap * gap;
        }
        if (bound >= best) continue;
        const std::uint32_t c = table_.find(centre + d);
        if (c == VoxelTable::kNone) continue;
        const Eigen::Vector3f qf = (rel - d.cast<double>() * voxel_size_).cast<float>();
        const std::size_t begin = c * capacity_, end = begin + cells_[c].count;
        for (std::size_t k = begin; k < end; ++k) {
            const double d2 = (offsets_[k] - qf).squaredNorm();
            if (d2 < best) {
                best = d2;
                best_k = k;
                found = true;
            }
        }
    }
    if (!found) return false;
    const Voxel& v = cells_[best_k / capacity_].voxel;
    out.point = corner(v) + offsets_[best_k].cast<double>();
    out.normal = with_normals_ ? normals_[best_k].cast<double>() : Eigen::Vector3d::Zero();
    out.squared_distance = best;
    return true;
}

std::size_t VoxelHashMap::memoryBytes() const {
    return cells_.capacity() * sizeof(Cell) + offsets_.capacity() * sizeof(Eigen::Vector3f) +
           normals_.capacity() * sizeof(Eigen::Vector3f) + table_.memoryBytes();
}

PointCloud VoxelHashMap::toCloud() const {
    PointCloud cloud;
    cloud.points.reserve(num_points_);
    if (with_normals_) cloud.normals.reserve(num_points_);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
        const Eigen::Vector3d base = corner(cells_[c].voxel);
        for (std::size_t k = c * capacity_; k < c * capacity_ + cells_[c].count; ++k) {
            cloud.points.push_back(base + offsets_[k].cast<double>());
            if (with_normals_) cloud.normals.push_back(normals_[k].cast<double>());
        }
    }
    return cloud;
}

}  // namespace lidarmesh
