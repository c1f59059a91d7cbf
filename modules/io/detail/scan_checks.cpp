#include "io/detail/scan_checks.hpp"

#include "core/error.hpp"
#include "io/detail/files.hpp"

namespace lidarmesh::io_detail {

void dropNonFinitePoints(Scan& scan, const std::string& path) {
    if (scan.empty()) throw DataError(path + ": empty scan (0 points); expected at least one");
    const std::size_t n = scan.size();
    std::size_t kept = 0;
    auto compact = [&](auto& values, std::size_t from, std::size_t to) {
        if (values.size() == n) values[to] = values[from];
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (!scan.points[i].allFinite()) continue;
        if (kept != i) {
            scan.points[kept] = scan.points[i];
            compact(scan.normals, i, kept);
            compact(scan.times, i, kept);
            compact(scan.intensities, i, kept);
            compact(scan.pixels, i, kept);
        }
        ++kept;
    }
    if (kept == 0) {
        throw DataError(path + ": all " + withThousands(n) +
                        " points have NaN or Inf coordinates; expected at least one finite point");
    }
    auto shrink = [&](auto& values) {
        if (values.size() == n) values.resize(kept);
    };
    scan.points.resize(kept);
    shrink(scan.normals);
    shrink(scan.times);
    shrink(scan.intensities);
    shrink(scan.pixels);
    scan.non_finite_dropped += n - kept;
}

}  // namespace lidarmesh::io_detail
