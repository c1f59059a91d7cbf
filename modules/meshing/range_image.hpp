#pragma once
// A scan as an organised range image: which point (if any) fills each pixel. Organised scans
// (a ToF camera: Scan::pixels) keep their own pixels; others are projected onto a spherical
// image, as PUMA projects a LiDAR sweep (Vizzo et al. 2021, Sec. III-A): column from the
// azimuth, row from the elevation, the nearest point wins a pixel.

#include <vector>

#include "core/scan.hpp"

namespace lidarmesh {

struct SphericalImage {
    int width = 1024;
    int height = 64;
    double fov_up = 3.0;      // degrees
    double fov_down = -25.0;  // degrees
};

struct RangeImage {
    int width = 0;
    int height = 0;
    bool wraps = false;       // the last column neighbours the first (a 360-degree sweep)
    std::vector<int> points;  // per pixel (row-major), the point index or -1

    int at(int u, int v) const { return points[static_cast<std::size_t>(v) * width + u]; }

    // The scan's own pixels if it is organised, else the spherical projection.
    static RangeImage of(const Scan& scan, const SphericalImage& spherical);
};

}  // namespace lidarmesh
