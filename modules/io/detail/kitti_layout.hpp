#pragma once
// File names inside a KITTI sequence folder, shared by KittiSequence and writeKittiScan so
// that what the simulator writes is exactly what the reader looks for.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace lidarmesh::io_detail::kitti {

inline constexpr const char* kVelodyne = "velodyne";
inline constexpr const char* kTimestamps = "timestamps";
inline constexpr const char* kPixels = "pixels";
inline constexpr const char* kImageSize = "image_size.txt";
inline constexpr const char* kCalib = "calib.txt";
inline constexpr const char* kTimes = "times.txt";

inline constexpr const char* kTimesLayout = "float32 seconds since the sweep start, per point";
inline constexpr const char* kPixelsLayout = "int32 row-major pixel index, per point";

// "000042": KITTI's six-digit frame names.
std::string frameName(std::size_t index);

// `dir`/`subfolder`/`stem`.bin
std::filesystem::path sidecar(const std::filesystem::path& dir, const char* subfolder,
                              const std::string& stem);

struct ImageSize {
    int width = 0;
    int height = 0;
};
// image_size.txt of `dir` ("W H", both positive), nullopt if absent; DataError if malformed.
std::optional<ImageSize> readImageSize(const std::filesystem::path& dir);

}  // namespace lidarmesh::io_detail::kitti
