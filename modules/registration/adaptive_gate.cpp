#include "registration/adaptive_gate.hpp"

#include <cmath>

#include "core/checkpoint_archive.hpp"

namespace lidarmesh {

double AdaptiveGate::gate() const {
    if (samples_ == 0) return config_.initial;
    return config_.sigmas * std::sqrt(sum_squares_ / static_cast<double>(samples_));
}

double AdaptiveGate::modelError(const SE3& deviation) const {
    const double theta = logSO3(deviation.rotation()).norm();
    return deviation.translation().norm() + 2.0 * config_.max_range * std::sin(0.5 * theta);
}

void AdaptiveGate::update(const SE3& deviation) {
    const double error = modelError(deviation);
    if (error <= config_.min_motion) return;
    sum_squares_ += error * error;
    ++samples_;
}

void AdaptiveGate::save(CheckpointWriter& out) const {
    out.section("adaptive_gate");
    out.f64(sum_squares_);
    out.u64(samples_);
}

void AdaptiveGate::load(CheckpointReader& in) {
    in.section("adaptive_gate");
    sum_squares_ = in.f64();
    samples_ = in.u64();
}

}  // namespace lidarmesh
