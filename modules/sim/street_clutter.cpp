#include "sim/street_clutter.hpp"

#include <cmath>

namespace lidarmesh::sim {

ClutterObject randomClutter(Rng& rng) {
    ClutterObject o;
    const double pick = rng.uniform();
    if (pick < 0.3) {
        o.kind = ClutterKind::kBin;
        const double d = rng.uniform(0.45, 0.65);
        o.size = {d, d, rng.uniform(0.8, 1.1)};
    } else if (pick < 0.55) {
        o.kind = ClutterKind::kBollard;
        const double d = rng.uniform(0.15, 0.25);
        o.size = {d, d, rng.uniform(0.6, 1.1)};
    } else if (pick < 0.7) {
        o.kind = ClutterKind::kPost;
        o.size = {0.25, 0.2, rng.uniform(1.0, 1.2)};
    } else if (pick < 0.85) {
        o.kind = ClutterKind::kBench;
        o.size = {rng.uniform(1.0, 1.2), rng.uniform(0.45, 0.55), rng.uniform(0.8, 0.9)};
    } else {
        o.kind = ClutterKind::kCabinet;
        o.size = {rng.uniform(0.5, 0.9), rng.uniform(0.3, 0.5), rng.uniform(0.8, 1.2)};
    }
    return o;
}

void addClutter(MeshBuilder& b, const ClutterObject& o, const Eigen::Vector3d& ground,
                double heading) {
    const Eigen::Vector3d& s = o.size;
    switch (o.kind) {
        case ClutterKind::kBin:
        case ClutterKind::kBollard:
            b.addCylinder(ground, 0.5 * s.x(), s.z(), 8);
            break;
        case ClutterKind::kPost: {
            // A pole and the meter's head on it, the head's top at the full height.
            const double head = 0.35;
            b.addCylinder(ground, 0.04, s.z() - head, 6);
            b.addBox(ground + Eigen::Vector3d(0, 0, s.z() - head), {s.x(), s.y(), head}, heading,
                     true);
            break;
        }
        case ClutterKind::kBench: {
            // A seat block 0.45 m high and a back rest along its far edge (local +y).
            const double seat = 0.45, back = 0.06;
            b.addBox(ground, {s.x(), s.y(), seat}, heading);
            const Eigen::Vector3d across(-std::sin(heading), std::cos(heading), 0.0);
            b.addBox(ground + (0.5 * (s.y() - back)) * across + Eigen::Vector3d(0, 0, seat),
                     {s.x(), back, s.z() - seat}, heading);
            break;
        }
        case ClutterKind::kCabinet:
            b.addBox(ground, s, heading);
            break;
    }
}

}  // namespace lidarmesh::sim
