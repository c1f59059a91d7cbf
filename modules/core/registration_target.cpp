#include "core/registration_target.hpp"

namespace lidarmesh {

std::string toString(TargetKind kind) {
    if (kind == TargetKind::RayScene) return "ray_scene";
    return kind == TargetKind::Mesh ? "mesh" : "points";
}

}  // namespace lidarmesh
