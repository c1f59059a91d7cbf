#include "io/scan_source.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/folder_source.hpp"
#include "io/kitti_sequence.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

std::unique_ptr<ScanSource> openScanSource(const std::string& path, const std::string& sequence,
                                           const std::string& poses_file) {
    if (!fs::exists(path)) throw DataError(path + ": no such folder");
    if (!fs::is_directory(path)) {
        throw DataError(path +
                        ": expected a folder (a KITTI root, a KITTI sequence folder, or "
                        "a folder of .bin/.ply/.pcd scans)");
    }
    if (fs::is_directory(fs::path(path) / "sequences") ||
        fs::is_directory(fs::path(path) / "velodyne")) {
        return std::make_unique<KittiSequence>(path, sequence, poses_file);
    }
    return std::make_unique<FolderSource>(path, poses_file);
}

}  // namespace lidarmesh
