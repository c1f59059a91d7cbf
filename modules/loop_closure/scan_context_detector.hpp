#pragma once
// loop_closure.detector: {type: scan_context} - Scan Context place recognition (Kim and Kim,
// IROS 2018; scan_context.hpp): the `candidates` keyframes whose ring keys are nearest the
// query's (Sec. III-C, here by brute force over the keys: a few thousand 20-vectors), each then
// compared under every column shift (Eq. 6); the best is proposed if its distance is below
// `max_distance`. The last `exclude_recent` keyframes are not searched (the same place, just
// driven through).

#include "loop_closure/detector.hpp"

namespace lidarmesh {

class ScanContextDetector : public LoopDetector {
public:
    struct Config : lidarmesh::Config<Config> {
        int rings = 20;           // the paper's N_r
        int sectors = 60;         // N_s
        double max_range = 80.0;  // L_max [m]
        double height_offset = 2.0;
        int candidates = 10;         // ring-key neighbours compared in full
        double max_distance = 0.25;  // Eq. (5) threshold to propose a loop
        int exclude_recent = 50;     // keyframes before the query not searched
        template <class V>
        void fields(V& v) {
            v("rings", rings, "rings of the polar grid (N_r)");
            v("sectors", sectors, "sectors of the polar grid (N_s)");
            v("max_range", max_range, "radius of the grid [m] (L_max)");
            v("height_offset", height_offset, "added to point heights so the ground is > 0 [m]");
            v("candidates", candidates, "keyframes nearest by ring key compared in full");
            v("max_distance", max_distance, "descriptor distance below which a loop is proposed");
            v("exclude_recent", exclude_recent, "the last N keyframes are not searched");
        }
        void validate(const ConfigNode& node) const {
            require(rings >= 1, node, "rings", ">= 1", rings);
            require(sectors >= 2, node, "sectors", ">= 2", sectors);
            require(max_range > 0.0, node, "max_range", "> 0", max_range);
            require(candidates >= 1, node, "candidates", ">= 1", candidates);
            require(max_distance > 0.0 && max_distance <= 1.0, node, "max_distance", "in (0, 1]",
                    max_distance);
            require(exclude_recent >= 1, node, "exclude_recent", ">= 1", exclude_recent);
        }
    };
    explicit ScanContextDetector(const Config& config) : config_(config) {}

    void describe(Keyframe& keyframe, const std::vector<Eigen::Vector3d>& level) const override;
    std::optional<LoopCandidate> query(const std::vector<Keyframe>& keyframes) const override;

private:
    Config config_;
};

}  // namespace lidarmesh
