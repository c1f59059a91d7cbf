#include "core/trajectory.hpp"

namespace lidarmesh {

std::vector<double> Trajectory::distances() const {
    std::vector<double> d(poses.size(), 0.0);
    for (std::size_t i = 1; i < poses.size(); ++i) {
        d[i] = d[i - 1] + (poses[i].translation() - poses[i - 1].translation()).norm();
    }
    return d;
}

}  // namespace lidarmesh
