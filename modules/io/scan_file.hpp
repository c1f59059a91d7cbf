#pragma once
// Single scan files. Every reader returns a scan with at least one point and only finite
// coordinates: points with a NaN or Inf coordinate (a driver's "no return") are left out and
// counted in Scan::non_finite_dropped; a file with no finite point, or a bad one, is a
// lidarmesh::DataError naming the file and the problem.

#include <string>

#include "core/scan.hpp"

namespace lidarmesh {

// KITTI Velodyne .bin: float32 x y z reflectance per point, little-endian, no header.
// Fills points and intensities.
Scan readKittiBin(const std::string& path);
// The same for the bytes of such a file (what readKittiBin reads); `path` names it in messages.
Scan parseKittiBin(const std::string& bytes, const std::string& path);
// Writes points and intensities (0 where the scan has none), atomically.
void writeKittiBin(const std::string& path, const Scan& scan);

// By extension: .bin (KITTI), .ply (vertex x y z, and nx ny nz / intensity when present) or
// .pcd (x y z, and normal_x normal_y normal_z / intensity when present, read with PCL).
Scan readScanFile(const std::string& path);

// A .ply scan from the bytes of the file (what readScanFile reads for .ply), with the same
// checks; `path` names it in messages.
Scan parsePlyScan(const std::string& bytes, const std::string& path);

}  // namespace lidarmesh
