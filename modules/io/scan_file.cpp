#include "io/scan_file.hpp"

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/detail/scan_checks.hpp"
#include "io/detail/scan_readers.hpp"

namespace lidarmesh {

Scan readScanFile(const std::string& path) {
    const std::string ext = io_detail::extensionOf(path);
    if (ext == ".bin") return readKittiBin(path);
    if (ext == ".ply") return parsePlyScan(io_detail::readFileBytes(path), path);
    Scan scan;
    if (ext == ".pcd") {
        scan = io_detail::readPcdScan(path);
    } else {
        const std::string what =
            ext.empty() ? "no file extension" : "unknown extension '" + ext + "'";
        throw DataError(path + ": " + what + "; valid scan files: .bin (KITTI), .ply, .pcd");
    }
    io_detail::dropNonFinitePoints(scan, path);
    return scan;
}

Scan parsePlyScan(const std::string& bytes, const std::string& path) {
    Scan scan = io_detail::plyScan(bytes, path);
    io_detail::dropNonFinitePoints(scan, path);
    return scan;
}

}  // namespace lidarmesh
