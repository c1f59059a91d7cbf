#pragma once
// One LiDAR sweep (or one depth image) in the sensor frame.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lidarmesh {

struct Scan {
    std::vector<Eigen::Vector3d> points;   // metres, sensor frame
    std::vector<Eigen::Vector3d> normals;  // empty, or one per point; zero = no valid normal
    std::vector<double> times;       // empty, or per point, seconds relative to the sweep start
    std::vector<float> intensities;  // empty, or per point (KITTI reflectance)
    // Organised sensors (a ToF camera, a range image): the row-major pixel of each point in a
    // width x height image; empty for unorganised scans.
    std::vector<int> pixels;
    int width = 0;
    int height = 0;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // sensor centre in this frame
    double stamp = 0.0;                                // seconds
    // Points the reader left out for NaN / Inf coordinates (drivers' "no return" points).
    std::size_t non_finite_dropped = 0;

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
    bool hasNormals() const { return !points.empty() && normals.size() == points.size(); }
    bool hasTimes() const { return !points.empty() && times.size() == points.size(); }
    bool isOrganised() const { return width > 0 && height > 0 && pixels.size() == points.size(); }
};

}  // namespace lidarmesh
