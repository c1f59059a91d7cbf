#pragma once
// The registered scans as up to N points (with normals) per voxel: the map of KISS-ICP (Vizzo
// et al., RA-L 2023, Sec. III-C), updated in place - each scan inserts into voxels that have
// room and removes voxels that left the range around the sensor; nothing is rebuilt.
//
// Layout, for the search: cells are dense (a removed cell is replaced by the last one), each
// with a fixed block of N points, stored as float offsets from the voxel's corner (exact to
// 1e-7 of a voxel wherever the map is) next to float normals; a VoxelTable maps voxels to cells.
//
// nearest() visits the query's voxel and its 26 neighbours, skipping any whose box lies
// farther than the best distance found so far: it returns the exact nearest map point whenever
// that point is within one voxel of the query, and otherwise the nearest among those 27 voxels.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/point_cloud.hpp"
#include "core/voxel_table.hpp"

namespace lidarmesh {

class VoxelHashMap {
public:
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
    // Bytes held: the cells' blocks and the table.
    std::size_t memoryBytes() const;
    // Every point (and normal) in world coordinates, cell by cell.
    PointCloud toCloud() const;

private:
    struct Cell {
        Voxel voxel;
        std::uint32_t count;
    };
    Eigen::Vector3d corner(const Voxel& v) const { return v.cast<double>() * voxel_size_; }
    void removeCell(std::size_t c);

    double voxel_size_;
    std::size_t capacity_;  // points per voxel
    bool with_normals_ = false;
    bool decided_ = false;
    std::size_t num_points_ = 0;
    std::vector<Cell> cells_;
    std::vector<Eigen::Vector3f> offsets_;  // cells_.size() * capacity_, from the voxel corner
    std::vector<Eigen::Vector3f> normals_;  // the same size, or empty
    VoxelTable table_;
};

}  // namespace lidarmesh
