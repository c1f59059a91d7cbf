#include "meshing/range_image.hpp"

#include <cmath>

namespace lidarmesh {

RangeImage RangeImage::of(const Scan& scan, const SphericalImage& s) {
    RangeImage image;
    if (scan.isOrganised()) {
        image.width = scan.width;
        image.height = scan.height;
        image.points.assign(static_cast<std::size_t>(scan.width) * scan.height, -1);
        for (std::size_t i = 0; i < scan.size(); ++i) {
            const int p = scan.pixels[i];
            if (p >= 0 && p < scan.width * scan.height) image.points[p] = static_cast<int>(i);
        }
        return image;
    }
    image.width = s.width;
    image.height = s.height;
    image.wraps = true;
    image.points.assign(static_cast<std::size_t>(s.width) * s.height, -1);
    std::vector<double> range(image.points.size(), 0.0);
    const double up = s.fov_up * M_PI / 180.0;
    const double fov = (s.fov_up - s.fov_down) * M_PI / 180.0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const Eigen::Vector3d d = scan.points[i] - scan.origin;
        const double r = d.norm();
        if (!(r > 0.0)) continue;
        const double azimuth = std::atan2(d.y(), d.x());
        const double elevation = std::asin(d.z() / r);
        const int u =
            static_cast<int>(std::floor(0.5 * (1.0 - azimuth / M_PI) * s.width)) % s.width;
        const int v = static_cast<int>(std::floor((up - elevation) / fov * s.height));
        if (v < 0 || v >= s.height) continue;
        const std::size_t p = static_cast<std::size_t>(v) * s.width + (u < 0 ? u + s.width : u);
        if (image.points[p] < 0 || r < range[p]) {
            image.points[p] = static_cast<int>(i);
            range[p] = r;
        }
    }
    return image;
}

}  // namespace lidarmesh
