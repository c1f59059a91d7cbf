#include "registration/adaptive_gate.hpp"

#include <cmath>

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

}  // namespace lidarmesh
