#include "core/registration_target.hpp"

namespace lidarmesh {

std::string toString(TargetKind kind) { return kind == TargetKind::Mesh ? "mesh" : "points"; }

}  // namespace lidarmesh
