#pragma once
// A simulated box room (8 m x 6 m x 3 m) scanned 10 times by a 64-beam LiDAR with 2 cm range
// noise along a 0.9 m path: the data of the TSDF map tests.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "raycast/embree_scene.hpp"
#include "sim/frame_scene.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/random.hpp"
#include "sim/spinning_lidar.hpp"

namespace lidarmesh::room_test {

inline const Eigen::Vector3d kRoomMin(-4.0, -3.0, 0.0), kRoomMax(4.0, 3.0, 3.0);

// Distance from a point inside the room to its nearest wall, floor or ceiling, that surface's
// inward normal, and the distance to the second nearest.
inline double wallDistance(const Eigen::Vector3d& p, Eigen::Vector3d* inward = nullptr,
                           double* second = nullptr) {
    double best = std::numeric_limits<double>::max(), next = best;
    if (inward) inward->setZero();
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            const double plane = side ? kRoomMax[axis] : kRoomMin[axis];
            const double d = std::abs(p[axis] - plane);
            if (d < best) {
                next = best;
                best = d;
                if (inward) *inward = (side ? -1.0 : 1.0) * Eigen::Vector3d::Unit(axis);
            } else if (d < next) {
                next = d;
            }
        }
    }
    if (second) *second = next;
    return best;
}

struct RoomScans {
    std::vector<Scan> scans;
    std::vector<SE3> poses;
    std::vector<Eigen::Vector3d> observed;  // noise-free hits, world frame
};

// Ten scans of the box room from (0.3, 0.4, 1.4) moving 0.1 m a scan along x; the noise of
// scan i is drawn from deriveSeed(seed, i).
inline RoomScans roomScans(std::uint64_t seed) {
    TriangleMesh room;
    sim::MeshBuilder(room).addBox({0.0, 0.0, 0.0}, kRoomMax - kRoomMin, 0.0, true);
    const EmbreeScene scene(room);
    sim::LidarConfig lidar;
    lidar.azimuth_steps = 1024;
    lidar.min_range = 0.5;
    const sim::SpinningLidar sensor(sim::SpinningLidar::uniformElevations(64, 55.0, -55.0), lidar);
    RoomScans out;
    for (int i = 0; i < 10; ++i) {
        const SE3 pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3 + 0.1 * i, 0.4, 1.4));
        sim::Rng rng(sim::deriveSeed(seed, sim::kSensorNoiseStream, static_cast<std::uint64_t>(i)));
        sim::Measurement m;
        sensor.measure(
            sim::FrameScene(scene), [pose](double) { return pose; }, 0.0, rng, m);
        out.scans.push_back(m.scan);
        out.poses.push_back(pose);
        for (const auto& h : m.observed) out.observed.push_back(h.point);
    }
    return out;
}

}  // namespace lidarmesh::room_test
