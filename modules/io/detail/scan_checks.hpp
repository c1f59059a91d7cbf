#pragma once
// What every scan reader applies before handing a scan on.

#include <string>

#include "core/scan.hpp"

namespace lidarmesh::io_detail {

// Drops the points with a NaN or Inf coordinate - drivers and PCL's organised clouds deliver
// "no return" points as NaN - with their normals, times, intensities and pixels, so an
// organised scan keeps its layout (the pixel of each point left), and counts them in
// scan.non_finite_dropped. DataError naming `path` if the scan has no points, or none finite.
void dropNonFinitePoints(Scan& scan, const std::string& path);

}  // namespace lidarmesh::io_detail
