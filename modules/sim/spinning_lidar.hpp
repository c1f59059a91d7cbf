#pragma once
// sensor: hdl64 | lidar - a spinning multi-beam LiDAR. Each of `azimuth_steps` firings a turn
// sends one ray per beam; the sweep starts facing backwards (azimuth 180 deg) and turns
// clockwise seen from above, so the scan's cut is behind the vehicle. With motion distortion
// every firing is cast from the pose at its own time and its points are reported in the sensor
// frame at that time, as a LiDAR driver does (the skew a deskewing stage must undo); Scan::times
// then holds each point's time since the sweep start, whose pose is the frame's ground truth.
// On foliage (World::foliage) a return comes from a leaf inside the crown, or, through a gap,
// not at all.

#include <memory>
#include <vector>

#include "core/config.hpp"
#include "sim/sensor_model.hpp"

namespace lidarmesh::sim {

struct LidarConfig : lidarmesh::Config<LidarConfig> {
    int beams = 64;             // sensor: lidar only (hdl64 has its own 64 angles)
    double fov_up = 2.0;        // deg, sensor: lidar only
    double fov_down = -24.9;    // deg, sensor: lidar only
    int azimuth_steps = 2000;   // firings a turn
    double rate = 10.0;         // turns a second
    double min_range = 1.0;     // m, closer returns are discarded
    double max_range = 120.0;   // m
    double range_noise = 0.02;  // m, Gaussian, along the beam
    double dropout = 0.01;      // probability that a return is lost
    bool motion_distortion = false;
    double foliage_depth = 0.0;  // m, mean depth of a return inside foliage (0 = on its surface)
    double foliage_pass = 0.0;   // probability that a ray into foliage returns nothing

    template <class V>
    void fields(V& v) {
        v("beams", beams, "beams of sensor: lidar, spread evenly over [fov_down, fov_up]");
        v("fov_up", fov_up, "highest beam [deg] (sensor: lidar)");
        v("fov_down", fov_down, "lowest beam [deg] (sensor: lidar)");
        v("azimuth_steps", azimuth_steps, "firings per turn");
        v("rate", rate, "turns per second [Hz]");
        v("min_range", min_range, "[m]");
        v("max_range", max_range, "[m]");
        v("range_noise", range_noise, "Gaussian range noise sigma [m]");
        v("dropout", dropout, "probability that a return is lost");
        v("motion_distortion", motion_distortion,
          "cast each firing from the pose at its time; stamps points (Scan::times)");
        v("foliage_depth", foliage_depth,
          "mean of the exponential depth of a return inside a tree crown or bush [m], 0 = none");
        v("foliage_pass", foliage_pass,
          "probability that a ray into a tree crown or bush passes through (no return)");
    }
    void validate(const ConfigNode& node) const;
};

class SpinningLidar : public SensorModel {
public:
    // The Velodyne HDL-64E S2 of KITTI (Geiger et al. 2013): 26.9 deg vertical field of view
    // from +2 to -24.9 deg, an upper block of 32 lasers 1/3 deg apart from +2 deg down to
    // -8.33 deg and a lower block of 32 about 1/2 deg apart from -8.87 to -24.87 deg.
    static std::vector<double> hdl64Elevations();
    // `beams` angles evenly spread from `up` to `down` degrees.
    static std::vector<double> uniformElevations(int beams, double up, double down);

    SpinningLidar(std::vector<double> elevations_deg, const LidarConfig& config);

    double period() const override { return 1.0 / config_.rate; }
    double maxRange() const override { return config_.max_range; }
    void measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0, Rng& rng,
                 Measurement& out) const override;
    std::unique_ptr<SensorModel> densePass(int factor) const override;

    std::size_t raysPerSweep() const { return directions_.size(); }

private:
    double firingTime(int c) const { return period() * c / config_.azimuth_steps; }

    std::vector<double> elevations_;
    LidarConfig config_;
    bool observed_only_ = false;               // a dense pass
    std::vector<Eigen::Vector3d> directions_;  // sensor frame, firing-major, unit
};

}  // namespace lidarmesh::sim
