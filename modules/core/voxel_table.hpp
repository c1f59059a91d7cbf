#pragma once
// A flat hash table from voxel to a 32-bit slot: open addressing with linear probing, the key
// packed into one 64-bit word, Fibonacci hashing of that word (Knuth, TAOCP Vol. 3, 6.4), and
// backward-shift deletion, so a map can insert and remove voxels every scan without tombstones
// and without a node allocation per voxel (std::unordered_map allocates one and chases a
// pointer per lookup: the cache misses that made an earlier voxel index slower than a kd-tree).
//
// Coordinates are packed in 21 bits each (+-2^20 voxels: +-524 km at 0.5 m voxels); voxels
// 2^21 apart share a key, which a map cropped around the sensor never holds at once.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/voxel_hash.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

class VoxelTable {
public:
    static constexpr std::uint32_t kNone = ~std::uint32_t{0};

    // Room for `expected` voxels before the first rehash.
    explicit VoxelTable(std::size_t expected = 32) {
        std::size_t capacity = 64;
        while (capacity < 2 * expected) capacity *= 2;
        rehash(capacity);
    }

    // The slot stored for v, or kNone.
    std::uint32_t find(const Voxel& v) const {
        const std::uint64_t key = pack(v);
        for (std::size_t i = home(key);; i = (i + 1) & mask_) {
            const Entry& e = entries_[i];
            if (e.key == key) return e.slot;
            if (e.key == kEmpty) return kNone;
        }
    }
    // Inserts v -> slot unless v is present; returns the stored slot and whether it inserted.
    std::pair<std::uint32_t, bool> insert(const Voxel& v, std::uint32_t slot);
    // Points the existing entry of v at `slot` (a map moving its cells).
    void assign(const Voxel& v, std::uint32_t slot);
    // Removes v if present.
    void erase(const Voxel& v);

    std::size_t size() const { return size_; }
    std::size_t memoryBytes() const { return entries_.capacity() * sizeof(Entry); }

    // The entries as they lie (voxel_hash_map_checkpoint.cpp).
    void save(CheckpointWriter& out) const;
    void load(CheckpointReader& in);

private:
    struct Entry {
        std::uint64_t key;
        std::uint32_t slot;
    };
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // no packed key has bit 63

    static std::uint64_t pack(const Voxel& v) {
        constexpr std::uint64_t bits = 0x1FFFFF;
        return ((static_cast<std::uint64_t>(v.x()) & bits) << 42) |
               ((static_cast<std::uint64_t>(v.y()) & bits) << 21) |
               (static_cast<std::uint64_t>(v.z()) & bits);
    }
    std::size_t home(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    std::size_t position(std::uint64_t key) const;  // index of key's entry, or npos
    void rehash(std::size_t capacity);

    std::vector<Entry> entries_;
    std::size_t mask_ = 0;
    int shift_ = 0;
    std::size_t size_ = 0;
};

}  // namespace lidarmesh
