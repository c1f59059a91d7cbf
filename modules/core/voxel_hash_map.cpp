#include "core/voxel_hash_map.hpp"

#include <algorithm>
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

std::uint32_t* VoxelHashMap::cellSlot(const Voxel& v) {
    const std::uint32_t b = brick_table_.find(brickOf(v));
    return b == VoxelTable::kNone ? nullptr : &bricks_[b][indexInBrick(v)];
}

std::uint32_t VoxelHashMap::findCell(const Voxel& v) const {
    const std::uint32_t b = brick_table_.find(brickOf(v));
    return b == VoxelTable::kNone ? VoxelTable::kNone : bricks_[b][indexInBrick(v)];
}

std::uint32_t VoxelHashMap::findOrAddCell(const Voxel& v) {
    const auto [b, new_brick] =
        brick_table_.insert(brickOf(v), static_cast<std::uint32_t>(bricks_.size()));
    if (new_brick) {
        bricks_.emplace_back();
        bricks_.back().fill(VoxelTable::kNone);
        brick_keys_.push_back(brickOf(v));
        brick_cells_.push_back(0);
    }
    std::uint32_t& entry = bricks_[b][indexInBrick(v)];
    if (entry == VoxelTable::kNone) {
        entry = static_cast<std::uint32_t>(cells_.size());
        cells_.push_back({v, 0});
        blocks_.resize(cells_.size() * 6 * capacity_);
        ++brick_cells_[b];
    }
    return entry;
}

void VoxelHashMap::insert(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& normals) {
    if (points.empty()) return;
    if (!decided_) {
        with_normals_ = normals.size() == points.size();
        decided_ = true;
    }
    const bool given = with_normals_ && normals.size() == points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Voxel v = voxelOf(points[i], voxel_size_);
        const std::uint32_t c = findOrAddCell(v);
        Cell& cell = cells_[c];
        if (cell.count >= capacity_) continue;
        const std::size_t k = cell.count++;
        const Eigen::Vector3d offset = points[i] - corner(v);
        float* b = block(c);
        for (std::size_t a = 0; a < 3; ++a) {
            b[a * capacity_ + k] = static_cast<float>(offset[a]);
            b[(3 + a) * capacity_ + k] = given ? static_cast<float>(normals[i][a]) : 0.0F;
        }
        ++num_points_;
    }
}

void VoxelHashMap::removeCell(std::size_t c) {
    const Voxel v = cells_[c].voxel;
    num_points_ -= cells_[c].count;
    const std::uint32_t b = brick_table_.find(brickOf(v));
    bricks_[b][indexInBrick(v)] = VoxelTable::kNone;
    if (--brick_cells_[b] == 0) {
        // The brick is empty: the last brick takes its place.
        brick_table_.erase(brick_keys_[b]);
        if (b + 1 != bricks_.size()) {
            bricks_[b] = bricks_.back();
            brick_keys_[b] = brick_keys_.back();
            brick_cells_[b] = brick_cells_.back();
            brick_table_.assign(brick_keys_[b], b);
        }
        bricks_.pop_back();
        brick_keys_.pop_back();
        brick_cells_.pop_back();
    }
    const std::size_t last = cells_.size() - 1;
    if (c != last) {
        cells_[c] = cells_[last];
        std::copy_n(block(last), 6 * capacity_, block(c));
        *cellSlot(cells_[c].voxel) = static_cast<std::uint32_t>(c);
    }
    cells_.pop_back();
    blocks_.resize(cells_.size() * 6 * capacity_);
}

void VoxelHashMap::removeFartherThan(const Eigen::Vector3d& centre, double radius) {
    const double r2 = radius * radius;
    // From the back: a cell moved into a freed place has already been kept.
    for (std::size_t c = cells_.size(); c-- > 0;) {
        if ((pointOf(c, 0) - centre).squaredNorm() > r2) removeCell(c);
    }
}

Eigen::Vector3d VoxelHashMap::pointOf(std::size_t c, std::size_t k) const {
    const float* b = block(c);
    return corner(cells_[c].voxel) + Eigen::Vector3d(b[k], b[capacity_ + k], b[2 * capacity_ + k]);
}

Eigen::Vector3d VoxelHashMap::normalOf(std::size_t c, std::size_t k) const {
    const float* b = block(c) + 3 * capacity_;
    return {b[k], b[capacity_ + k], b[2 * capacity_ + k]};
}

bool VoxelHashMap::nearest(const Eigen::Vector3d& q, double max_distance, Neighbor& out) const {
    constexpr int m = (1 << kBrickBits) - 1;
    const Voxel centre = voxelOf(q, voxel_size_);
    const Eigen::Vector3d rel = q - corner(centre);  // in [0, voxel)^3
    // Per axis, the squared gap from q to the neighbour below, its own voxel, the one above,
    // and the side q is nearer to.
    double gap[3][3];
    int near_side[3];
    for (int a = 0; a < 3; ++a) {
        gap[a][0] = rel[a] * rel[a];
        gap[a][1] = 0.0;
        gap[a][2] = (voxel_size_ - rel[a]) * (voxel_size_ - rel[a]);
        near_side[a] = 2 * rel[a] < voxel_size_ ? -1 : 1;
    }
    // The (at most 8) bricks the 27 voxels fall in, looked up once each, on first use.
    const Brick* bricks[27];
    bool looked_up[27] = {};
    float best = static_cast<float>(max_distance * max_distance);
    constexpr std::size_t kNotFound = ~std::size_t{0};
    std::size_t best_cell = 0, best_k = kNotFound;
    float d2[1024];  // capacity_ <= 1000 (the map's config)

    auto visit = [&](const Voxel& d) {
        // Squared distance from q to the neighbour's box: a lower bound for its points.
        const double bound = gap[0][d.x() + 1] + gap[1][d.y() + 1] + gap[2][d.z() + 1];
        if (bound >= best) return;
        const Voxel v = centre + d;
        int slot = 0;
        for (int a = 0; a < 3; ++a) {
            const int local = (centre[a] & m) + d[a];
            slot = 3 * slot + (local < 0 ? 0 : (local > m ? 2 : 1));
        }
        if (!looked_up[slot]) {
            const std::uint32_t index = brick_table_.find(brickOf(v));
            bricks[slot] = index == VoxelTable::kNone ? nullptr : &bricks_[index];
            looked_up[slot] = true;
        }
        if (bricks[slot] == nullptr) return;
        const std::uint32_t c = (*bricks[slot])[indexInBrick(v)];
        if (c == VoxelTable::kNone) return;
        const Eigen::Vector3d qv = rel - d.cast<double>() * voxel_size_;
        const float qx = static_cast<float>(qv.x()), qy = static_cast<float>(qv.y()),
                    qz = static_cast<float>(qv.z());
        const float* x = block(c);
        const float* y = x + capacity_;
        const float* z = y + capacity_;
        const std::size_t n = cells_[c].count;
        // The distances vectorise (structure of arrays); the arg-min runs over them after.
        for (std::size_t k = 0; k < n; ++k) {
            const float dx = x[k] - qx, dy = y[k] - qy, dz = z[k] - qz;
            d2[k] = dx * dx + dy * dy + dz * dz;
        }
        for (std::size_t k = 0; k < n; ++k) {
            if (d2[k] < best) {
                best = d2[k];
                best_cell = c;
                best_k = k;
            }
        }
    };

    // First the octant of q: its voxel and the 7 on its nearer sides, nearest first. Every
    // other voxel lies at least half a voxel away on some axis, so once a point within that
    // distance is found they are all skipped with one test (the callgrind count of a search
    // halved against a bound test for each of the 26).
    for (const Voxel& o : kOffsets) {
        if (o.minCoeff() < 0) continue;  // kOffsets' 0/1 entries: the octant's shape, in order
        visit(Voxel(o.x() * near_side[0], o.y() * near_side[1], o.z() * near_side[2]));
    }
    const double far =
        std::min({gap[0][1 - near_side[0]], gap[1][1 - near_side[1]], gap[2][1 - near_side[2]]});
    if (best > far) {
        for (const Voxel& d : kOffsets) {
            bool in_octant = true;
            for (int a = 0; a < 3; ++a) in_octant &= d[a] == 0 || d[a] == near_side[a];
            if (!in_octant) visit(d);
        }
    }
    if (best_k == kNotFound) return false;
    out.point = pointOf(best_cell, best_k);
    out.normal = with_normals_ ? normalOf(best_cell, best_k) : Eigen::Vector3d::Zero();
    out.squared_distance = best;
    return true;
}

std::size_t VoxelHashMap::memoryBytes() const {
    return cells_.capacity() * sizeof(Cell) + blocks_.capacity() * sizeof(float) +
           bricks_.capacity() * sizeof(Brick) +
           brick_keys_.capacity() * (sizeof(Voxel) + sizeof(std::uint32_t)) +
           brick_table_.memoryBytes();
}

PointCloud VoxelHashMap::toCloud() const {
    PointCloud cloud;
    cloud.points.reserve(num_points_);
    if (with_normals_) cloud.normals.reserve(num_points_);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
        for (std::size_t k = 0; k < cells_[c].count; ++k) {
            cloud.points.push_back(pointOf(c, k));
            if (with_normals_) cloud.normals.push_back(normalOf(c, k));
        }
    }
    return cloud;
}

}  // namespace lidarmesh
