#include "core/voxel_hash_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lidarmesh {

VoxelHashMap::VoxelHashMap(double voxel_size, int max_points_per_voxel)
    : voxel_size_(voxel_size),
      inverse_voxel_size_(1.0 / voxel_size),
      capacity_(static_cast<std::size_t>(max_points_per_voxel)) {
    if (!(voxel_size > 0.0) || max_points_per_voxel < 1 ||
        max_points_per_voxel > kMaxPointsPerVoxel) {
        throw std::invalid_argument(
            "VoxelHashMap: voxel_size must be > 0 and max_points_per_voxel "
            "in [1, " +
            std::to_string(kMaxPointsPerVoxel) + "]");
    }
}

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
        fitChunks();
        ++brick_cells_[b];
    }
    return entry;
}

void VoxelHashMap::fitChunks() {
    const std::size_t needed = (cells_.size() + kChunkCells - 1) / kChunkCells;
    while (chunks_.size() < needed) {
        chunks_.push_back(std::make_unique<float[]>(kChunkCells * 6 * capacity_));
    }
    // One spare chunk is kept, so a map at a chunk's edge does not free and allocate in turn.
    while (chunks_.size() > needed + 1) chunks_.pop_back();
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
        const Voxel v = voxelOfScaled(points[i], inverse_voxel_size_);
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
    fitChunks();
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
    const Voxel centre = voxelOfScaled(q, inverse_voxel_size_);
    const Eigen::Vector3d rel = q - corner(centre);  // in [0, voxel)^3
    // gap[a][s]: squared distance from q to the face of its voxel on side s (0: below, 1:
    // above) of axis a. A neighbour's box lies the sum of its sides' gaps away: a lower bound
    // for its points.
    double gap[3][2];
    for (int a = 0; a < 3; ++a) {
        gap[a][0] = rel[a] * rel[a];
        gap[a][1] = (voxel_size_ - rel[a]) * (voxel_size_ - rel[a]);
    }
    // The (at most 8) bricks the 27 voxels fall in, looked up once each, on first use.
    const Brick* bricks[27];
    bool looked_up[27] = {};
    float best = static_cast<float>(max_distance * max_distance);
    constexpr std::size_t kNotFound = ~std::size_t{0};
    std::size_t best_cell = 0, best_k = kNotFound;
    float d2[kMaxPointsPerVoxel];

    auto visit = [&](const Voxel& d) {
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

    // Nearest first: the query's voxel, its faces, then edges and corners made only of the
    // sides still open (nearer than the best so far). Callgrind: testing the bound of each
    // of the 26 neighbours instead was 45 % of a search's instructions.
    visit(Voxel::Zero());
    for (int a = 0; a < 3; ++a) {
        for (int s = 0; s < 2; ++s) {
            if (gap[a][s] >= best) continue;
            Voxel d = Voxel::Zero();
            d[a] = 2 * s - 1;
            visit(d);
        }
    }
    int open[3][2], num_open[3];
    for (int a = 0; a < 3; ++a) {
        num_open[a] = 0;
        for (int s = 0; s < 2; ++s) {
            if (gap[a][s] < best) open[a][num_open[a]++] = s;
        }
    }
    for (int a = 0; a < 3; ++a) {  // edges: two axes off the centre
        for (int b = a + 1; b < 3; ++b) {
            for (int i = 0; i < num_open[a]; ++i) {
                for (int j = 0; j < num_open[b]; ++j) {
                    const int sa = open[a][i], sb = open[b][j];
                    if (gap[a][sa] + gap[b][sb] >= best) continue;
                    Voxel d = Voxel::Zero();
                    d[a] = 2 * sa - 1;
                    d[b] = 2 * sb - 1;
                    visit(d);
                }
            }
        }
    }
    for (int i = 0; i < num_open[0]; ++i) {  // corners
        for (int j = 0; j < num_open[1]; ++j) {
            for (int k = 0; k < num_open[2]; ++k) {
                const int sx = open[0][i], sy = open[1][j], sz = open[2][k];
                if (gap[0][sx] + gap[1][sy] + gap[2][sz] >= best) continue;
                visit(Voxel(2 * sx - 1, 2 * sy - 1, 2 * sz - 1));
            }
        }
    }
    if (best_k == kNotFound) return false;
    out.point = pointOf(best_cell, best_k);
    out.normal = with_normals_ ? normalOf(best_cell, best_k) : Eigen::Vector3d::Zero();
    out.squared_distance = best;
    return true;
}

std::size_t VoxelHashMap::memoryBytes() const {
    return cells_.capacity() * sizeof(Cell) +
           chunks_.size() * kChunkCells * 6 * capacity_ * sizeof(float) +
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
