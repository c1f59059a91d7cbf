#pragma once
// The per-format scan readers behind readScanFile. They return what the file holds; the
// caller applies dropNonFinitePoints().

#include <string>

#include "core/scan.hpp"

namespace lidarmesh::io_detail {

// Vertex x y z, and nx ny nz / intensity when present (our own PLY parser).
Scan readPlyScan(const std::string& path);
// x y z, and normal_x normal_y normal_z / intensity when present (PCL's PCD reader).
Scan readPcdScan(const std::string& path);

}  // namespace lidarmesh::io_detail
