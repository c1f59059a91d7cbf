#include "io/detail/scan_checks.hpp"

#include <sstream>

#include "core/error.hpp"
#include "io/detail/files.hpp"

namespace lidarmesh::io_detail {

void checkScan(const Scan& scan, const std::string& path) {
    if (scan.empty()) throw DataError(path + ": empty scan (0 points); expected at least one");
    std::size_t bad = 0;
    std::size_t first = 0;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        if (scan.points[i].allFinite()) continue;
        if (bad++ == 0) first = i;
    }
    if (bad == 0) return;
    const Eigen::Vector3d& p = scan.points[first];
    std::ostringstream msg;
    msg << path << ": " << withThousands(bad) << " of " << withThousands(scan.size())
        << " points have NaN or Inf coordinates, the first is point " << first << " (" << p.x()
        << ", " << p.y() << ", " << p.z() << "); every coordinate must be finite";
    throw DataError(msg.str());
}

}  // namespace lidarmesh::io_detail
