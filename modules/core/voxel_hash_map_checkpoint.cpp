// VoxelHashMap and VoxelTable in a run checkpoint (core/checkpoint_archive.hpp): what they
// hold, in the order they hold it, with the vectors' capacities, so that the loaded map gives
// the same searches, the same cell order after removals and the same memoryBytes().

#include <algorithm>

#include "core/checkpoint_archive.hpp"
#include "core/voxel_hash_map.hpp"
#include "core/voxel_table.hpp"

namespace lidarmesh {

void VoxelTable::save(CheckpointWriter& out) const {
    out.section("voxel_table");
    out.u64(entries_.capacity());
    out.u64(entries_.size());
    for (const Entry& e : entries_) {
        out.u64(e.key);
        out.pod(e.slot);
    }
    out.u64(mask_);
    out.pod(shift_);
    out.u64(size_);
}

void VoxelTable::load(CheckpointReader& in) {
    in.section("voxel_table");
    const std::uint64_t capacity = in.u64();
    const std::uint64_t n = in.count(sizeof(std::uint64_t) + sizeof(std::uint32_t));
    if (capacity < n) in.fail("a capacity below the size");
    std::vector<Entry> entries;
    entries.reserve(capacity);
    for (std::uint64_t i = 0; i < n; ++i) {
        Entry e;
        e.key = in.u64();
        e.slot = in.pod<std::uint32_t>();
        entries.push_back(e);
    }
    const std::uint64_t mask = in.u64();
    const int shift = in.pod<int>();
    const std::uint64_t size = in.u64();
    if (n == 0 || mask != n - 1 || (n & (n - 1)) != 0 || size > n) in.fail("an invalid table");
    entries_ = std::move(entries);
    mask_ = mask;
    shift_ = shift;
    size_ = size;
}

void VoxelHashMap::save(CheckpointWriter& out) const {
    out.section("voxel_hash_map");
    out.f64(voxel_size_);
    out.u64(capacity_);
    out.boolean(with_normals_);
    out.boolean(decided_);
    out.u64(num_points_);
    out.u64(cells_.capacity());
    out.u64(cells_.size());
    for (std::size_t c = 0; c < cells_.size(); ++c) {
        out.pod(cells_[c].voxel);
        out.pod(cells_[c].count);
        // The points held (the rest of the block is never read).
        const float* b = block(c);
        for (std::size_t a = 0; a < 6; ++a) {
            out.bytes(b + a * capacity_, cells_[c].count * sizeof(float));
        }
    }
    out.u64(chunks_.size());
    out.u64(bricks_.capacity());
    out.u64(bricks_.size());
    for (std::size_t b = 0; b < bricks_.size(); ++b) {
        out.pod(bricks_[b]);
        out.pod(brick_keys_[b]);
        out.pod(brick_cells_[b]);
    }
    out.u64(brick_keys_.capacity());
    out.u64(brick_cells_.capacity());
    brick_table_.save(out);
}

void VoxelHashMap::load(CheckpointReader& in) {
    in.section("voxel_hash_map");
    const double voxel_size = in.f64();
    const std::uint64_t capacity = in.u64();
    if (voxel_size != voxel_size_ || capacity != capacity_) {
        in.fail("a map of " + std::to_string(voxel_size) + " m voxels and " +
                std::to_string(capacity) + " points a voxel, configured: " +
                std::to_string(voxel_size_) + " m, " + std::to_string(capacity_));
    }
    with_normals_ = in.boolean();
    decided_ = in.boolean();
    num_points_ = in.u64();
    const std::uint64_t cell_capacity = in.u64();
    const std::uint64_t cells = in.count(sizeof(Voxel) + sizeof(std::uint32_t));
    cells_.clear();
    cells_.reserve(std::max<std::uint64_t>(cell_capacity, cells));
    chunks_.clear();
    std::size_t points = 0;
    for (std::uint64_t c = 0; c < cells; ++c) {
        Cell cell;
        cell.voxel = in.pod<Voxel>();
        cell.count = in.pod<std::uint32_t>();
        if (cell.count > capacity_) in.fail("a voxel holding more points than its capacity");
        cells_.push_back(cell);
        fitChunks();
        float* b = block(c);
        for (std::size_t a = 0; a < 6; ++a) in.bytes(b + a * capacity_, cell.count * sizeof(float));
        points += cell.count;
    }
    if (points != num_points_) in.fail("a point count that does not add up");
    const std::uint64_t chunks = in.u64();
    if (chunks < chunks_.size() || chunks > chunks_.size() + 1) in.fail("an invalid chunk count");
    while (chunks_.size() < chunks) {
        chunks_.push_back(std::make_unique<float[]>(kChunkCells * 6 * capacity_));
    }
    const std::uint64_t brick_capacity = in.u64();
    const std::uint64_t bricks = in.count(sizeof(Brick));
    bricks_.clear();
    brick_keys_.clear();
    brick_cells_.clear();
    bricks_.reserve(std::max<std::uint64_t>(brick_capacity, bricks));
    for (std::uint64_t b = 0; b < bricks; ++b) {
        bricks_.push_back(in.pod<Brick>());
        brick_keys_.push_back(in.pod<Voxel>());
        brick_cells_.push_back(in.pod<std::uint32_t>());
        for (const std::uint32_t c : bricks_.back()) {
            if (c != VoxelTable::kNone && c >= cells_.size()) in.fail("a brick naming no cell");
        }
    }
    brick_keys_.reserve(in.u64());
    brick_cells_.reserve(in.u64());
    brick_table_.load(in);
    if (brick_table_.size() != bricks_.size()) in.fail("a brick table of another size");
}

}  // namespace lidarmesh
