#include "core/timings.hpp"

namespace lidarmesh {

void FrameTimings::add(const std::string& stage, double seconds) {
    for (auto& [name, s] : stages) {
        if (name == stage) {
            s += seconds;
            return;
        }
    }
    stages.emplace_back(stage, seconds);
}

double FrameTimings::get(const std::string& stage) const {
    for (const auto& [name, s] : stages) {
        if (name == stage) return s;
    }
    return 0.0;
}

double FrameTimings::total() const {
    double t = 0.0;
    for (const auto& [name, s] : stages) t += s;
    return t;
}

}  // namespace lidarmesh
