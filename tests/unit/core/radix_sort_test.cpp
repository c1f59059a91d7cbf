#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/radix_sort.hpp"

using namespace lidarmesh;

TEST_CASE("radix sort orders by key and keeps equal keys in their order", "[core][radix]") {
    std::mt19937_64 rng(5);
    // Keys of every width the passes split on: a few bits, one pass, three, all 64.
    for (const int bits : {3, 11, 30, 64}) {
        const std::uint64_t mask = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
        std::vector<std::pair<std::uint64_t, int>> items(5000);
        for (int i = 0; i < 5000; ++i) items[i] = {rng() & mask, i};
        std::vector<std::pair<std::uint64_t, int>> expected = items;
        std::stable_sort(expected.begin(), expected.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        radixSort(items, [](const std::pair<std::uint64_t, int>& e) { return e.first; });
        INFO("key bits " << bits);
        CHECK(items == expected);
    }
    std::vector<std::uint64_t> keys = {9, 0, ~std::uint64_t{0}, 3, 0, 1u << 20};
    radixSort(keys);
    CHECK(keys == std::vector<std::uint64_t>{0, 0, 3, 9, 1u << 20, ~std::uint64_t{0}});
}
