// KITTI odometry calibration (devkit_odometry readme): calib.txt holds "P0:".."P3:" camera
// projections and "Tr:", the 3x4 row-major transform from the velodyne to the left camera.
#include <sstream>

#include "core/error.hpp"
#include "io/detail/text_rows.hpp"
#include "io/kitti_sequence.hpp"

namespace lidarmesh {

SE3 readKittiCalibration(const std::string& calib_txt) {
    return parseKittiCalibration(io_detail::readTextFile(calib_txt), calib_txt);
}

SE3 parseKittiCalibration(const std::string& text, const std::string& calib_txt) {
    std::istringstream in(text);
    std::string line, keys, bad;
    std::vector<double> values;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos) continue;
        const std::string key = line.substr(0, colon);
        // "Tr_velo_to_cam" is the same transform in the KITTI object benchmark's files.
        if (key != "Tr" && key != "Tr_velo_to_cam") {
            keys += (keys.empty() ? "" : ", ") + key;
            continue;
        }
        const std::string where = calib_txt + ":" + std::to_string(number) + ": ";
        if (!io_detail::parseNumbers(std::string_view(line).substr(colon + 1), values, bad)) {
            throw DataError(where + io_detail::notANumber(bad));
        }
        if (values.size() != 12) {
            throw DataError(where + "'Tr:' has " + std::to_string(values.size()) +
                            " numbers; expected 12 (3x4 row-major, velodyne -> left camera)");
        }
        Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) T(r, c) = values[4 * r + c];
        }
        return SE3(T);
    }
    throw DataError(calib_txt + ": no 'Tr:' line (12 numbers, velodyne -> left camera); found " +
                    (keys.empty() ? std::string("no calibration lines") : "only " + keys));
}

Trajectory cameraToLidar(const Trajectory& camera_poses, const SE3& Tr) {
    Trajectory lidar;
    lidar.stamps = camera_poses.stamps;
    lidar.poses.reserve(camera_poses.size());
    const SE3 Tr_inv = Tr.inverse();
    for (const SE3& T_cam : camera_poses.poses) lidar.poses.push_back(Tr_inv * T_cam * Tr);
    return lidar;
}

}  // namespace lidarmesh
