#pragma once
// Per-scan preparation before registration: range crop, and a voxel filter for the source.

#include "core/scan.hpp"

namespace lidarmesh {

// Keeps the points whose range from the sensor is within [min_range, max_range], with every
// per-point array (normals, times, intensities, pixels) kept in step.
Scan cropRange(const Scan& scan, double min_range, double max_range);

// One point per voxel of size `voxel` (the first one seen, as KISS-ICP does), with its per-point
// data. voxel <= 0 returns the scan unchanged.
Scan voxelDownsample(const Scan& scan, double voxel);

}  // namespace lidarmesh
