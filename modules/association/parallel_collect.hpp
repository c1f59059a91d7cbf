#pragma once
// Runs `find(i, local)` for i in [0, n) on all cores, each thread filling its own
// Correspondences, then concatenates them in source order, so results do not depend on the
// thread schedule.

#include <algorithm>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "association/correspondences.hpp"

namespace lidarmesh {

template <class Find>
void parallelCollect(std::size_t n, Correspondences& out, Find&& find) {
    constexpr std::size_t kChunk = 2048;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<Correspondences> parts(chunks);
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        Correspondences& local = parts[c];
        const std::size_t end = std::min(n, (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < end; ++i) find(i, local);
    });
    out.clear();
    std::size_t total = 0;
    for (const auto& p : parts) total += p.size();
    out.reserve(total);
    for (const auto& p : parts) {
        out.source.insert(out.source.end(), p.source.begin(), p.source.end());
        out.target.insert(out.target.end(), p.target.begin(), p.target.end());
        out.normal.insert(out.normal.end(), p.normal.begin(), p.normal.end());
    }
}

}  // namespace lidarmesh
