#pragma once
// normals: {type: range_image} - PUMA's normals (Vizzo et al. 2021, Sec. III-A): project the
// scan to a W x H spherical range image (nearest point wins a pixel), then take the cross
// product of the right neighbour (wrapping at the image seam) and the lower neighbour,
// oriented towards the sensor.
//
// The vertex map is one point per pixel, the nearest, in row-major pixel order, as an organised
// W x H scan: points beyond max_range, outside the vertical field of view or behind a nearer
// point of their pixel drop out, leaving at most W x H points (65536 at 1024 x 64).
//   vertex_map: none    every point keeps its place and gets its pixel's normal;
//   vertex_map: scan    the scan is replaced by its vertex map, for registration and mapping
//                       alike (the reference);
//   vertex_map: registration
//                       registration uses the vertex map (half the rays), the map receives
//                       every point with its normal (a denser mesh).
//
// max_gap: two neighbouring pixels are the same surface when they lie within max_gap x range
// of each other. The ground is the surface seen at the most grazing angle: from a sensor h
// above it, two beams dtheta apart meet it about d^2 dtheta / h apart at range d, which for a
// 64-beam sensor (dtheta 0.42-0.5 deg, h 1.73 m) is 0.21-0.25 d at 50 m. The default 0.3
// keeps the ground out to 50-60 m; at 0.1 every ground point beyond about 25 m lost its
// normal, so the mesher never saw it (on the simulated city at ground-truth poses, the Poisson
// map recalled 30 % of the ground truth 30-40 m from the path and 12 % at 40-60 m, where the
// raw points recalled 69 % and 50 %).

#include <string>
#include <vector>

#include "normals/normal_estimator.hpp"

namespace lidarmesh {

class RangeImageNormals : public NormalEstimator {
public:
    struct Config : lidarmesh::Config<Config> {
        int width = 1024;
        int height = 64;
        double fov_up = 3.0;      // degrees
        double fov_down = -25.0;  // degrees
        double max_range = 50.0;  // metres; farther points get no normal
        // Neighbours farther apart than this (relative to range) are not the same surface.
        double max_gap = 0.3;  // fraction of the range
        std::string vertex_map = "none";
        template <class V>
        void fields(V& v) {
            v("width", width, "range image columns");
            v("height", height, "range image rows (beams)");
            v("fov_up", fov_up, "upper edge of the vertical field of view [deg]");
            v("fov_down", fov_down, "lower edge of the vertical field of view [deg]");
            v("max_range", max_range, "points beyond this range get no normal [m]");
            v("max_gap", max_gap, "largest neighbour distance, as a fraction of the range");
            v("vertex_map", vertex_map, Choices{"none", "scan", "registration"},
              "none | scan: the scan becomes its range image's vertex map (the reference) | "
              "registration: register the vertex map, map every point");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit RangeImageNormals(const Config& config) : config_(config) {}
    void compute(Scan& scan) const override;
    std::optional<Scan> computeWithSource(Scan& scan) const override;

private:
    struct Projection {
        std::vector<int> pixel_of;  // per point: its pixel (row-major), or -1
        std::vector<int> winner;    // per pixel: the nearest point in it, or -1
        std::vector<double> range;  // per point
    };
    Projection project(const Scan& scan) const;
    // Fills scan.normals; the projection it made, for the vertex map.
    Projection fillNormals(Scan& scan) const;
    Scan vertexMap(const Scan& scan, const std::vector<int>& winner) const;
    Config config_;
};

}  // namespace lidarmesh
