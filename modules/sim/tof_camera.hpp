#pragma once
// sensor: tof - a time-of-flight depth camera like the MESA SwissRanger SR4000 of the PPM
// paper (Cahier et al. 2011): 176 x 144 pixels over 43.6 x 34.6 deg (0.25 deg a pixel), a
// radial distance per pixel with noise proportional to it, and "flying pixels" where a pixel
// straddles a depth edge and reports a distance between the two surfaces. The optical axis is
// the sensor's x axis (y left, z up, like the LiDAR); pixel (u, v) counts from the top left,
// and the scan is organised: Scan::pixels[i] = v * width + u.

#include <memory>
#include <vector>

#include "core/config.hpp"
#include "sim/sensor_model.hpp"

namespace lidarmesh::sim {

struct TofConfig : lidarmesh::Config<TofConfig> {
    int width = 176;
    int height = 144;
    double fov_horizontal = 43.6;  // deg
    double fov_vertical = 34.6;    // deg
    double rate = 10.0;            // frames a second
    double min_range = 0.1;        // m
    double max_range = 5.0;        // m (the SR4000's non-ambiguous range at 30 MHz)
    double relative_noise = 0.01;  // sigma as a fraction of the distance
    double dropout = 0.0;
    double flying_pixels = 0.3;    // probability that a pixel on a depth edge flies
    double edge_threshold = 0.05;  // relative distance jump to a neighbour that makes an edge

    template <class V>
    void fields(V& v) {
        v("width", width, "pixels");
        v("height", height, "pixels");
        v("fov_horizontal", fov_horizontal, "[deg]");
        v("fov_vertical", fov_vertical, "[deg]");
        v("rate", rate, "frames per second [Hz]");
        v("min_range", min_range, "[m]");
        v("max_range", max_range, "[m]");
        v("relative_noise", relative_noise, "Gaussian distance noise sigma / distance");
        v("dropout", dropout, "probability that a pixel has no return");
        v("flying_pixels", flying_pixels, "probability that a depth-edge pixel flies");
        v("edge_threshold", edge_threshold, "relative jump to a neighbour that is a depth edge");
    }
    void validate(const ConfigNode& node) const;
};

class TofCamera : public SensorModel {
public:
    explicit TofCamera(const TofConfig& config);

    double period() const override { return 1.0 / config_.rate; }
    double maxRange() const override { return config_.max_range; }
    void measure(const FrameScene& scene, const PoseAtTime& pose_at, double t0, Rng& rng,
                 Measurement& out) const override;
    std::unique_ptr<SensorModel> densePass(int factor) const override;

private:
    TofConfig config_;
    bool observed_only_ = false;               // a dense pass
    std::vector<Eigen::Vector3d> directions_;  // sensor frame, row-major pixels, unit
};

}  // namespace lidarmesh::sim
