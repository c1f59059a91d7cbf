#include "io/trajectory_io.hpp"

#include "core/error.hpp"
#include "io/detail/text_rows.hpp"

namespace lidarmesh {

Trajectory readPoses(const std::string& path) {
    const auto rows = io_detail::readNumberRows(path);
    if (rows.empty()) throw DataError(path + ": no poses in the file");
    const std::size_t columns = rows.front().values.size();
    if (columns == 12) return readKittiPoses(path);
    if (columns == 8) return readTumPoses(path);
    throw DataError(path + ":" + std::to_string(rows.front().line) + ": " +
                    std::to_string(columns) +
                    " numbers; a pose line is 12 (KITTI 3x4 row-major) or 8 (TUM stamp tx ty tz "
                    "qx qy qz qw)");
}

}  // namespace lidarmesh
