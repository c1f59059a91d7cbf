#include "core/registration_target.hpp"

namespace lidarmesh {

std::string toString(TargetKind kind) {
    switch (kind) {
        case TargetKind::Mesh:
            return "mesh";
        case TargetKind::Points:
            return "points";
        case TargetKind::Voxels:
            return "voxel points";
        case TargetKind::RayScene:
            return "ray_scene";
    }
    return "?";
}

}  // namespace lidarmesh
