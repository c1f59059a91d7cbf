#pragma once
// The adaptive correspondence gate of KISS-ICP (Vizzo et al., "KISS-ICP: In Defense of
// Point-to-Point ICP", RA-L 2023, Sec. III-C): how far the constant-velocity prediction was
// off, measured as the largest displacement its error causes on a point at max_range, is
// tracked over the scans, and pairs farther apart than `sigmas` times its root mean square
// are outliers. Scans whose prediction was off by less than min_motion leave the estimate
// alone (a vehicle standing still says nothing about how wrong the model can be); until one
// has come, the gate is `initial`.
//
//   registration:
//     gate: {adaptive: true, initial: 2.0, min_motion: 0.1, max_range: 100.0, sigmas: 3.0}
//
// With adaptive: false (the default) the association's own max_distance is the gate.

#include "core/config.hpp"
#include "core/se3.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

struct AdaptiveGateConfig : Config<AdaptiveGateConfig> {
    bool adaptive = false;
    double initial = 2.0;     // metres
    double min_motion = 0.1;  // metres
    double max_range = 100.0;
    double sigmas = 3.0;
    template <class V>
    void fields(V& v) {
        v("adaptive", adaptive,
          "true: gate pairs at sigmas x the RMS deviation of the motion model (KISS-ICP); "
          "false: the association's max_distance");
        v("initial", initial, "the gate until a deviation has been measured [m]");
        v("min_motion", min_motion,
          "scans whose prediction was off by less than this do not count [m]");
        v("max_range", max_range, "range at which a rotation error is measured [m]");
        v("sigmas", sigmas, "the gate in RMS deviations");
    }
    void validate(const ConfigNode& node) const {
        require(initial > 0.0, node, "initial", "> 0", initial);
        require(min_motion >= 0.0, node, "min_motion", ">= 0", min_motion);
        require(max_range > 0.0, node, "max_range", "> 0", max_range);
        require(sigmas > 0.0, node, "sigmas", "> 0", sigmas);
    }
};

class AdaptiveGate {
public:
    explicit AdaptiveGate(const AdaptiveGateConfig& config) : config_(config) {}
    // The gate for the next scan [m].
    double gate() const;
    // After a scan registered: `deviation` = prediction^-1 * estimate.
    void update(const SE3& deviation);
    // The displacement `deviation` causes on a point at max_range: |t| + 2 r sin(theta / 2).
    double modelError(const SE3& deviation) const;
    // The deviations measured so far (a run's checkpoint).
    void save(CheckpointWriter& out) const;
    void load(CheckpointReader& in);

private:
    AdaptiveGateConfig config_;
    double sum_squares_ = 0.0;
    std::size_t samples_ = 0;
};

}  // namespace lidarmesh
