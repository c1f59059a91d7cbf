#include "io/scan_source.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/bag_source.hpp"
#include "io/detail/files.hpp"
#include "io/folder_source.hpp"
#include "io/kitti_sequence.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

std::unique_ptr<ScanSource> openScanSource(const std::string& path, const std::string& sequence,
                                           const std::string& poses_file,
                                           const std::string& topic) {
    if (!fs::exists(path)) throw DataError(path + ": no such folder or file");
    if (fs::is_regular_file(path) && io_detail::extensionOf(path) == ".bag") {
        return std::make_unique<BagSource>(path, topic, poses_file);
    }
    if (!fs::is_directory(path)) {
        throw DataError(path +
                        ": expected a folder (a KITTI root, a KITTI sequence folder, or "
                        "a folder of .bin/.ply/.pcd scans) or a ROS 1 bag (.bag)");
    }
    if (!topic.empty()) {
        throw ConfigError("--topic " + topic +
                          ": a topic selects the scans of a ROS bag (.bag), "
                          "and " +
                          path + " is a folder");
    }
    if (fs::is_directory(fs::path(path) / "sequences") ||
        fs::is_directory(fs::path(path) / "velodyne")) {
        return std::make_unique<KittiSequence>(path, sequence, poses_file);
    }
    return std::make_unique<FolderSource>(path, poses_file);
}

}  // namespace lidarmesh
