#pragma once
// A simulated range sensor: casts its rays into a FrameScene from a moving pose and returns
// the scan it would record, plus the noise-free surface points it hit (for the ground truth).

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "sim/frame_scene.hpp"
#include "sim/random.hpp"

namespace lidarmesh::sim {

// A ray's true first hit on the static world, in world coordinates.
struct SurfaceHit {
    Eigen::Vector3d point;
    Eigen::Vector3d origin;  // where the ray started
    int triangle;            // of the static mesh
};

struct Measurement {
    Scan scan;                         // sensor frame at the frame's start time
    std::vector<SurfaceHit> observed;  // static hits only
    RayBatch rays;                     // the rays cast, in world coordinates, and their hits

    // Empties everything but keeps the memory, for the next frame.
    void clear();
};

// Sensor to world at time t (seconds).
using PoseAtTime = std::function<SE3(double)>;

class SensorModel {
public:
    virtual ~SensorModel() = default;

    // Seconds per frame (a LiDAR sweep, a camera frame).
    virtual double period() const = 0;
    virtual double maxRange() const = 0;
    // The frame starting at t0 into `out` (cleared first; pass the same one frame after frame
    // to allocate nothing); noise, dropouts and the like are drawn from `rng`.
    virtual void measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0, Rng& rng,
                         Measurement& out) const = 0;
    // The same sensor `factor` times denser in each direction, without noise or dropouts: it
    // finds the surfaces the sensor sees, for the ground-truth cloud, and so records only
    // Measurement::observed (its scan stays empty).
    virtual std::unique_ptr<SensorModel> densePass(int factor) const = 0;
};

}  // namespace lidarmesh::sim
