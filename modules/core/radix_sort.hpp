#pragma once
// Stable least-significant-digit radix sort by a 64-bit key, 11 bits a pass and only as many
// passes as the largest key needs. For the many short keys of mesh work (grid cells, packed
// vertex indices, position hashes), where comparison sorts were a quarter of a decimation's
// time (fusion/mesh_decimation.hpp).

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace lidarmesh {

// Sorts `items` by key(item) (a std::uint64_t), keeping the order of equal keys.
template <class T, class KeyOf>
void radixSort(std::vector<T>& items, KeyOf key) {
    constexpr int kBits = 11;
    constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
    std::uint64_t largest = 0;
    for (const T& item : items) largest = std::max(largest, static_cast<std::uint64_t>(key(item)));
    if (largest == 0) return;
    std::vector<T> other(items.size());
    std::vector<std::size_t> start(kMask + 1);
    for (int shift = 0; shift < 64 && (largest >> shift) != 0; shift += kBits) {
        std::fill(start.begin(), start.end(), 0);
        for (const T& item : items) ++start[(key(item) >> shift) & kMask];
        std::size_t sum = 0;
        for (auto& s : start) sum += std::exchange(s, sum);
        for (const T& item : items) other[start[(key(item) >> shift) & kMask]++] = item;
        items.swap(other);
    }
}

inline void radixSort(std::vector<std::uint64_t>& keys) {
    radixSort(keys, [](std::uint64_t k) { return k; });
}

}  // namespace lidarmesh
