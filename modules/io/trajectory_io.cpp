#include "io/trajectory_io.hpp"

#include "core/error.hpp"
#include "io/detail/pose_rows.hpp"

namespace lidarmesh {

Trajectory readPoses(const std::string& path) {
    return parsePoses(io_detail::readTextFile(path), path);
}

Trajectory parsePoses(const std::string& text, const std::string& path) {
    const auto rows = io_detail::parseNumberRows(text, path);
    if (rows.empty()) throw DataError(path + ": no poses in the file");
    const std::size_t columns = rows.front().values.size();
    if (columns == 12) return io_detail::kittiPosesFromRows(rows, path);
    if (columns == 8) return io_detail::tumPosesFromRows(rows, path);
    throw DataError(path + ":" + std::to_string(rows.front().line) + ": " +
                    std::to_string(columns) +
                    " numbers; a pose line is 12 (KITTI 3x4 row-major) or 8 (TUM stamp tx ty tz "
                    "qx qy qz qw)");
}

}  // namespace lidarmesh
