#include "loop_closure/scan_context_detector.hpp"

#include <algorithm>
#include <utility>

namespace lidarmesh {

void ScanContextDetector::describe(Keyframe& keyframe,
                                   const std::vector<Eigen::Vector3d>& level) const {
    ScanContextParams p;
    p.rings = config_.rings;
    p.sectors = config_.sectors;
    p.max_range = config_.max_range;
    p.height_offset = config_.height_offset;
    keyframe.descriptor = makeScanContext(level, p);
}

std::optional<LoopCandidate> ScanContextDetector::query(
    const std::vector<Keyframe>& keyframes) const {
    if (keyframes.empty()) return std::nullopt;
    const Keyframe& q = keyframes.back();
    const std::size_t exclude = static_cast<std::size_t>(config_.exclude_recent);
    if (keyframes.size() <= exclude + 1) return std::nullopt;
    const std::size_t searchable = keyframes.size() - 1 - exclude;
    // Sec. III-C: the nearest ring keys first.
    std::vector<std::pair<double, std::size_t>> by_key;
    by_key.reserve(searchable);
    for (std::size_t i = 0; i < searchable; ++i) {
        double d = 0.0;
        for (std::size_t r = 0; r < q.descriptor.ring_key.size(); ++r) {
            const double e = q.descriptor.ring_key[r] - keyframes[i].descriptor.ring_key[r];
            d += e * e;
        }
        by_key.emplace_back(d, i);
    }
    const std::size_t k = std::min(by_key.size(), static_cast<std::size_t>(config_.candidates));
    std::partial_sort(by_key.begin(), by_key.begin() + static_cast<std::ptrdiff_t>(k),
                      by_key.end());
    std::optional<LoopCandidate> best;
    for (std::size_t j = 0; j < k; ++j) {
        const Keyframe& c = keyframes[by_key[j].second];
        const ScanContextMatch m = matchScanContexts(q.descriptor, c.descriptor);
        if (m.distance >= config_.max_distance) continue;
        if (best && m.distance >= best->score) continue;
        best = LoopCandidate{q.id, c.id, m.distance, m.yaw};
    }
    return best;
}

}  // namespace lidarmesh
