#pragma once
// Integer voxel coordinates and their hash, shared by the voxel maps and filters.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace lidarmesh {

using Voxel = Eigen::Vector3i;

inline Voxel voxelOf(const Eigen::Vector3d& p, double voxel_size) {
    return Voxel(static_cast<int>(std::floor(p.x() / voxel_size)),
                 static_cast<int>(std::floor(p.y() / voxel_size)),
                 static_cast<int>(std::floor(p.z() / voxel_size)));
}

// The same with the reciprocal of the voxel size given, for hot loops: a multiplication
// instead of three divisions a point (a point within an ulp of a voxel face may fall on the
// other side of it than voxelOf puts it).
inline Voxel voxelOfScaled(const Eigen::Vector3d& p, double inverse_voxel_size) {
    return Voxel(static_cast<int>(std::floor(p.x() * inverse_voxel_size)),
                 static_cast<int>(std::floor(p.y() * inverse_voxel_size)),
                 static_cast<int>(std::floor(p.z() * inverse_voxel_size)));
}

// The spatial hash of Teschner et al. 2003 ("Optimized Spatial Hashing for Collision Detection").
struct VoxelHash {
    std::size_t operator()(const Voxel& v) const {
        const auto x = static_cast<std::uint32_t>(v.x());
        const auto y = static_cast<std::uint32_t>(v.y());
        const auto z = static_cast<std::uint32_t>(v.z());
        return static_cast<std::size_t>((x * 73856093u) ^ (y * 19349669u) ^ (z * 83492791u));
    }
};

}  // namespace lidarmesh
