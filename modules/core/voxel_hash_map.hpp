#pragma once
// The registered scans as up to N points (with normals) per voxel: the map of KISS-ICP (Vizzo
// et al., RA-L 2023, Sec. III-C), updated in place - each scan inserts into voxels that have
// room and removes voxels that left the range around the sensor; nothing is rebuilt.
//
// Layout, for the search (perf showed it bound by the work per query, not by the table):
// voxels are grouped in bricks of 8^3 (voxblox's blocks, Oleynikova et al., IROS 2017), found
// through a VoxelTable; a brick is a dense array of cell indices, so the 27 voxels around a
// query mostly resolve in one brick instead of 27 hash probes. Cells are dense (a removed cell
// is replaced by the last one), each a fixed block of N points stored as structure of arrays
// (x..., y..., z..., then the normals), float offsets from the voxel's corner (exact to 1e-7 of
// a voxel wherever the map is), so the distance loop over a voxel's points vectorises.
//
// nearest() visits the query's voxel and its 26 neighbours, skipping any whose box lies
// farther than the best distance found so far: it returns the exact nearest map point whenever
// that point is within one voxel of the query, and otherwise the nearest among those 27 voxels.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/point_cloud.hpp"
#include "core/voxel_table.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

class VoxelHashMap {
public:
    static constexpr int kMaxPointsPerVoxel = 1000;
    // Throws std::invalid_argument unless voxel_size > 0 and 1 <= max_points_per_voxel <=
    // kMaxPointsPerVoxel (the search keeps a voxel's distances on the stack).
    VoxelHashMap(double voxel_size, int max_points_per_voxel);

    // Adds world points (and their normals, when `normals` is not empty) to voxels with room.
    // Whether the map keeps normals is decided by the first call.
    void insert(const std::vector<Eigen::Vector3d>& points,
                const std::vector<Eigen::Vector3d>& normals);
    // Removes every voxel whose first point is farther than `radius` from `centre` (KISS-ICP).
    void removeFartherThan(const Eigen::Vector3d& centre, double radius);

    struct Neighbor {
        Eigen::Vector3d point;
        Eigen::Vector3d normal;  // zero when the map keeps none
        double squared_distance;
    };
    // The nearest map point within max_distance of q (see above), or false.
    bool nearest(const Eigen::Vector3d& q, double max_distance, Neighbor& out) const;

    double voxelSize() const { return voxel_size_; }
    bool hasNormals() const { return with_normals_; }
    bool empty() const { return num_points_ == 0; }
    std::size_t numPoints() const { return num_points_; }
    std::size_t numVoxels() const { return cells_.size(); }
    // Bytes held: the cells' point blocks, the bricks and the table.
    std::size_t memoryBytes() const;
    // Every point (and normal) in world coordinates, cell by cell.
    PointCloud toCloud() const;

    // The whole state, cell order and capacities included, so that a loaded map answers,
    // grows and reports memory exactly as the saved one would (voxel_hash_map_checkpoint.cpp).
    // load() throws DataError if the checkpoint's voxel size or capacity differ.
    void save(CheckpointWriter& out) const;
    void load(CheckpointReader& in);

private:
    static constexpr int kBrickBits = 3;  // 8^3 voxels a brick
    static constexpr int kBrickVoxels = 1 << (3 * kBrickBits);
    using Brick = std::array<std::uint32_t, kBrickVoxels>;  // cell index or kNone
    struct Cell {
        Voxel voxel;
        std::uint32_t count;
    };

    static Voxel brickOf(const Voxel& v) {
        return {v.x() >> kBrickBits, v.y() >> kBrickBits, v.z() >> kBrickBits};
    }
    static std::size_t indexInBrick(const Voxel& v) {
        constexpr int m = (1 << kBrickBits) - 1;
        return static_cast<std::size_t>(((v.x() & m) << (2 * kBrickBits)) |
                                        ((v.y() & m) << kBrickBits) | (v.z() & m));
    }
    Eigen::Vector3d corner(const Voxel& v) const { return v.cast<double>() * voxel_size_; }
    std::uint32_t* cellSlot(const Voxel& v);  // the brick entry of v, or nullptr
    std::uint32_t findCell(const Voxel& v) const;
    std::uint32_t findOrAddCell(const Voxel& v);
    void removeCell(std::size_t c);

    double voxel_size_;
    double inverse_voxel_size_;
    std::size_t capacity_;  // points per voxel
    bool with_normals_ = false;
    bool decided_ = false;
    std::size_t num_points_ = 0;
    std::vector<Cell> cells_;
    // Cell c's block: 6 * capacity_ floats, offsets from the voxel's corner x, y, z, then
    // normal x, y, z (zero without normals), capacity_ of each.
    // The blocks live in chunks of kChunkCells cells, so the map grows without moving (and
    // copying) what it holds: a doubling vector of them cost a 10 ms frame every few scans.
    static constexpr std::size_t kChunkCells = 1024;
    std::vector<std::unique_ptr<float[]>> chunks_;
    const float* block(std::size_t c) const {
        return chunks_[c / kChunkCells].get() + (c % kChunkCells) * 6 * capacity_;
    }
    float* block(std::size_t c) {
        return chunks_[c / kChunkCells].get() + (c % kChunkCells) * 6 * capacity_;
    }
    void fitChunks();  // one chunk per kChunkCells cells, rounded up
    Eigen::Vector3d pointOf(std::size_t c, std::size_t k) const;
    Eigen::Vector3d normalOf(std::size_t c, std::size_t k) const;
    std::vector<Brick> bricks_;
    std::vector<Voxel> brick_keys_;           // bricks_[b]'s brick coordinate
    std::vector<std::uint32_t> brick_cells_;  // cells in bricks_[b]
    VoxelTable brick_table_;
};

}  // namespace lidarmesh
