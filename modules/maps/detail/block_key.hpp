#pragma once
// A block of the TSDF (an OpenVDB leaf of 8^3 samples) named by its integer coordinate
// (sample index >> 3), packed into one 64-bit key for hashing: 21 bits an axis, so
// +-2^20 blocks (+-84 km at 0.1 m voxels) each way.

#include <cstdint>

#include <Eigen/Core>

namespace lidarmesh::maps_detail {

constexpr int kBlockShift = 3;
constexpr int kBlockSize = 1 << kBlockShift;  // samples along a block's edge

using BlockKey = std::uint64_t;

inline BlockKey blockKey(int x, int y, int z) {
    constexpr std::uint64_t mask = (std::uint64_t{1} << 21) - 1;
    constexpr int bias = 1 << 20;
    return ((static_cast<std::uint64_t>(x + bias) & mask) << 42) |
           ((static_cast<std::uint64_t>(y + bias) & mask) << 21) |
           (static_cast<std::uint64_t>(z + bias) & mask);
}

inline Eigen::Vector3i blockCoord(BlockKey key) {
    constexpr std::uint64_t mask = (std::uint64_t{1} << 21) - 1;
    constexpr int bias = 1 << 20;
    return {static_cast<int>((key >> 42) & mask) - bias,
            static_cast<int>((key >> 21) & mask) - bias, static_cast<int>(key & mask) - bias};
}

}  // namespace lidarmesh::maps_detail
