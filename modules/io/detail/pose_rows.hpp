#pragma once
// Pose files as rows of numbers (text_rows.hpp), shared by the KITTI and TUM readers and by
// readPoses, which tells them apart by the first row.

#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "io/detail/text_rows.hpp"

namespace lidarmesh::io_detail {

// DataError "path:line: ..." for a row that is not 12 numbers, or no rows.
Trajectory kittiPosesFromRows(const std::vector<NumberRow>& rows, const std::string& path);
// DataError for a row that is not 8 numbers, a zero quaternion, or no rows.
Trajectory tumPosesFromRows(const std::vector<NumberRow>& rows, const std::string& path);

}  // namespace lidarmesh::io_detail
