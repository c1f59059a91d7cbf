#include "loop_closure/scan_context.hpp"

#include <algorithm>
#include <cmath>

namespace lidarmesh {

ScanContext makeScanContext(const std::vector<Eigen::Vector3d>& points,
                            const ScanContextParams& params) {
    ScanContext sc;
    sc.rings = params.rings;
    sc.sectors = params.sectors;
    sc.bins.assign(static_cast<std::size_t>(params.rings * params.sectors), 0.0);
    const double ring_width = params.max_range / params.rings;
    const double sector_width = 2.0 * M_PI / params.sectors;
    for (const auto& p : points) {
        const double range = std::hypot(p.x(), p.y());
        if (range >= params.max_range || range <= 0.0) continue;
        const int r = std::min(params.rings - 1, static_cast<int>(range / ring_width));
        const double azimuth = std::atan2(p.y(), p.x()) + M_PI;  // [0, 2 pi]
        const int s = std::min(params.sectors - 1, static_cast<int>(azimuth / sector_width));
        double& bin = sc.bins[static_cast<std::size_t>(r * params.sectors + s)];
        bin = std::max(bin, p.z() + params.height_offset);  // Eq. (2): the greatest height
    }
    sc.ring_key.assign(static_cast<std::size_t>(params.rings), 0.0);
    for (int r = 0; r < params.rings; ++r) {
        double sum = 0.0;
        for (int s = 0; s < params.sectors; ++s) sum += sc.at(r, s);
        sc.ring_key[static_cast<std::size_t>(r)] = sum / params.sectors;
    }
    return sc;
}

ScanContextMatch matchScanContexts(const ScanContext& query, const ScanContext& candidate) {
    ScanContextMatch best;
    if (query.rings != candidate.rings || query.sectors != candidate.sectors) return best;
    const int n = query.sectors;
    // Column norms once; a column of all zeros matches nothing.
    std::vector<double> qn(static_cast<std::size_t>(n), 0.0), cn(static_cast<std::size_t>(n), 0.0);
    for (int s = 0; s < n; ++s) {
        for (int r = 0; r < query.rings; ++r) {
            qn[static_cast<std::size_t>(s)] += query.at(r, s) * query.at(r, s);
            cn[static_cast<std::size_t>(s)] += candidate.at(r, s) * candidate.at(r, s);
        }
    }
    for (int shift = 0; shift < n; ++shift) {
        double sum = 0.0;
        int valid = 0;
        for (int s = 0; s < n; ++s) {
            const int q = (s + shift) % n;  // query column q against candidate column s
            const double norms = qn[static_cast<std::size_t>(q)] * cn[static_cast<std::size_t>(s)];
            if (norms <= 0.0) continue;
            double dot = 0.0;
            for (int r = 0; r < query.rings; ++r) dot += query.at(r, q) * candidate.at(r, s);
            sum += 1.0 - dot / std::sqrt(norms);
            ++valid;
        }
        if (valid == 0) continue;
        const double distance = sum / valid;
        if (distance < best.distance) {
            best.distance = distance;
            best.shift = shift;
        }
    }
    // Query column s + shift sees what candidate column s sees: an object at the candidate's
    // azimuth a is at the query's a + shift * width, so the query is turned by -shift * width.
    double yaw = -best.shift * 2.0 * M_PI / n;
    if (yaw <= -M_PI) yaw += 2.0 * M_PI;
    best.yaw = yaw;
    return best;
}

}  // namespace lidarmesh
