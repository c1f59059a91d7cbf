#pragma once
// Scan filters: range crop and voxel downsampling, keeping every per-point array in step.

#include <cstddef>
#include <vector>

#include "core/scan.hpp"

namespace lidarmesh {

// The points keep[0], keep[1], ... in that order, with every per-point array kept in step
// (arrays whose size does not match the points are dropped).
Scan selectPoints(const Scan& scan, const std::vector<std::size_t>& keep);

// Keeps the points whose range from the sensor is within [min_range, max_range], with every
// per-point array (normals, times, intensities, pixels) kept in step.
Scan cropRange(const Scan& scan, double min_range, double max_range);

// One point per voxel of size `voxel`: the mean of the voxel's points (and normals), with the
// other per-point data of the first point seen. voxel <= 0 returns the scan unchanged.
Scan voxelDownsample(const Scan& scan, double voxel);

}  // namespace lidarmesh
