#pragma once
// Pose files. Two formats, told apart by their column count:
//   KITTI odometry: 12 numbers per line, the 3x4 matrix [R | t] row-major; line i = frame i.
//   TUM RGB-D:       8 numbers per line, "stamp tx ty tz qx qy qz qw" (Hamilton quaternion).
// Blank lines and lines starting with '#' are skipped. Poses are written with the shortest
// decimal text that reads back exactly, so write -> read is lossless.

#include <string>

#include "core/trajectory.hpp"

namespace lidarmesh {

// DataError "path:line: ..." for a line that is not 12 numbers; no stamps are read.
Trajectory readKittiPoses(const std::string& path);
// The same for the text of such a file; `path` names it in messages (likewise below).
Trajectory parseKittiPoses(const std::string& text, const std::string& path);
void writeKittiPoses(const std::string& path, const Trajectory& trajectory);

// Reads stamps too. The quaternion is normalised; a zero quaternion is a DataError.
Trajectory readTumPoses(const std::string& path);
Trajectory parseTumPoses(const std::string& text, const std::string& path);
// Without stamps, frame i is stamped i * 0.1 s (KITTI's 10 Hz, as KittiSequence assumes).
void writeTumPoses(const std::string& path, const Trajectory& trajectory);

// KITTI or TUM by the column count of the first pose line; any other count is a DataError.
Trajectory readPoses(const std::string& path);
Trajectory parsePoses(const std::string& text, const std::string& path);

}  // namespace lidarmesh
