// TUM RGB-D trajectory files: "stamp tx ty tz qx qy qz qw" per line (Sturm et al., IROS 2012,
// and the evo tool's "tum" format).
#include <cmath>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/pose_rows.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh {

namespace {
constexpr std::size_t kTumColumns = 8;
constexpr double kDefaultFramePeriod = 0.1;
}  // namespace

Trajectory readTumPoses(const std::string& path) {
    return parseTumPoses(io_detail::readTextFile(path), path);
}

Trajectory parseTumPoses(const std::string& text, const std::string& path) {
    return io_detail::tumPosesFromRows(io_detail::parseNumberRows(text, path), path);
}

Trajectory io_detail::tumPosesFromRows(const std::vector<io_detail::NumberRow>& rows,
                                       const std::string& path) {
    Trajectory trajectory;
    for (const auto& row : rows) {
        const auto& v = row.values;
        const std::string where = path + ":" + std::to_string(row.line) + ": ";
        if (v.size() != kTumColumns) {
            throw DataError(where + std::to_string(v.size()) +
                            " numbers; a TUM pose line is 8 (stamp tx ty tz qx qy qz qw)");
        }
        Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's constructor takes w first
        if (!(q.norm() > 1e-12)) throw DataError(where + "the quaternion is zero or NaN");
        q.normalize();
        trajectory.stamps.push_back(v[0]);
        trajectory.poses.emplace_back(q.toRotationMatrix(), Eigen::Vector3d(v[1], v[2], v[3]));
    }
    if (trajectory.empty()) throw DataError(path + ": no poses in the file");
    return trajectory;
}

void writeTumPoses(const std::string& path, const Trajectory& trajectory) {
    const bool stamped = trajectory.stamps.size() == trajectory.size();
    AtomicFile file(path);
    std::ostream& out = file.stream();
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const SE3& pose = trajectory.poses[i];
        const Eigen::Quaterniond q(pose.rotation());
        const Eigen::Vector3d& t = pose.translation();
        const double stamp = stamped ? trajectory.stamps[i] : kDefaultFramePeriod * i;
        const double values[kTumColumns] = {stamp, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
        for (std::size_t k = 0; k < kTumColumns; ++k) {
            out << (k == 0 ? "" : " ") << io_detail::formatExact(values[k]);
        }
        out << '\n';
    }
    file.commit();
}

}  // namespace lidarmesh
