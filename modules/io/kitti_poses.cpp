// KITTI odometry pose files: one 3x4 row-major [R | t] per line (the devkit's poses/NN.txt).
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/pose_rows.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh {

namespace {
constexpr std::size_t kKittiColumns = 12;
}

Trajectory readKittiPoses(const std::string& path) {
    return parseKittiPoses(io_detail::readTextFile(path), path);
}

Trajectory parseKittiPoses(const std::string& text, const std::string& path) {
    return io_detail::kittiPosesFromRows(io_detail::parseNumberRows(text, path), path);
}

Trajectory io_detail::kittiPosesFromRows(const std::vector<io_detail::NumberRow>& rows,
                                         const std::string& path) {
    Trajectory trajectory;
    for (const auto& row : rows) {
        if (row.values.size() != kKittiColumns) {
            throw DataError(path + ":" + std::to_string(row.line) + ": " +
                            std::to_string(row.values.size()) +
                            " numbers; a KITTI pose line is 12 (a 3x4 row-major [R | t])");
        }
        Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) T(r, c) = row.values[4 * r + c];
        }
        trajectory.poses.emplace_back(T);
    }
    if (trajectory.empty()) throw DataError(path + ": no poses in the file");
    return trajectory;
}

void writeKittiPoses(const std::string& path, const Trajectory& trajectory) {
    AtomicFile file(path);
    std::ostream& out = file.stream();
    for (const SE3& pose : trajectory.poses) {
        const Eigen::Matrix4d T = pose.matrix();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) {
                out << (r + c == 0 ? "" : " ") << io_detail::formatExact(T(r, c));
            }
        }
        out << '\n';
    }
    file.commit();
}

}  // namespace lidarmesh
