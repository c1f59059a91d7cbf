#include "maps/ppm_map.hpp"

namespace lidarmesh {

void PpmMap::integrate(const Scan& scan, const SE3& pose) {
    ppm_.integrate(scan, pose);
    // A new object each time: the association may still hold the previous one.
    target_ = std::make_shared<const TriangleMesh>(ppm_.localMesh(pose * scan.origin, nullptr));
    ++version_;
}

std::size_t PpmMap::memoryBytes() const {
    return ppm_.mesh().memoryBytes() + (target_ ? target_->memoryBytes() : 0);
}

std::vector<std::pair<std::string, std::size_t>> PpmMap::memoryParts() const {
    return {{"mesh", ppm_.mesh().memoryBytes()}, {"target", target_ ? target_->memoryBytes() : 0}};
}

}  // namespace lidarmesh
