#pragma once
// The checks every scan reader applies before handing a scan on.

#include <string>

#include "core/scan.hpp"

namespace lidarmesh::io_detail {

// DataError naming `path` if the scan has no points, or if any coordinate is NaN or Inf (the
// message gives the first bad point's index and the number of bad points).
void checkScan(const Scan& scan, const std::string& path);

}  // namespace lidarmesh::io_detail
