#include "sim/building.hpp"

#include <cmath>

namespace lidarmesh::sim {

Building::Side Building::sideFacing(const Eigen::Vector2d& outward) {
    if (std::abs(outward.x()) > std::abs(outward.y())) return outward.x() > 0 ? East : West;
    return outward.y() > 0 ? North : South;
}

void addBuilding(MeshBuilder& b, const Building& building, Rng& rng) {
    const double x0 = building.min.x(), y0 = building.min.y();
    const double x1 = building.max.x(), y1 = building.max.y();
    const double z = building.base, h = building.height;
    // Per side: the bottom-left corner seen from outside and the direction along the wall.
    struct SideFrame {
        Eigen::Vector3d origin, along;
        double width;
    };
    const std::array<SideFrame, 4> sides = {{
        {{x0, y0, z}, Eigen::Vector3d::UnitX(), x1 - x0},   // South
        {{x1, y0, z}, Eigen::Vector3d::UnitY(), y1 - y0},   // East
        {{x1, y1, z}, -Eigen::Vector3d::UnitX(), x1 - x0},  // North
        {{x0, y1, z}, -Eigen::Vector3d::UnitY(), y1 - y0},  // West
    }};
    for (int s = 0; s < 4; ++s) {
        const SideFrame& f = sides[s];
        if (building.facade[s]) {
            addFacade(b, f.origin, f.along, f.width, h, building.style, building.door_side == s,
                      rng);
        } else {
            addPlainWall(b, f.origin, f.along, f.width, h);
        }
    }
    b.addQuad({x0, y0, z + h}, {x1, y0, z + h}, {x1, y1, z + h}, {x0, y1, z + h});
}

}  // namespace lidarmesh::sim
