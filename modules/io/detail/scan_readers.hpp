#pragma once
// The per-format scan readers behind readScanFile. They return what the file holds; the
// caller applies dropNonFinitePoints().

#include <string>

#include "core/scan.hpp"

namespace lidarmesh::io_detail {

// Vertex x y z, and nx ny nz / intensity when present, from the bytes of a .ply file (our own
// PLY parser); `path` names it in messages.
Scan plyScan(const std::string& bytes, const std::string& path);
// x y z, and normal_x normal_y normal_z / intensity when present (PCL's PCD reader).
Scan readPcdScan(const std::string& path);

}  // namespace lidarmesh::io_detail
