#include "io/point_cloud_io.hpp"

#include <optional>

#include <tbb/parallel_for.h>

#include "core/scan.hpp"
#include "io/detail/files.hpp"
#include "io/detail/ply_header.hpp"
#include "io/detail/ply_writer.hpp"
#include "io/detail/scan_checks.hpp"
#include "io/scan_file.hpp"

namespace lidarmesh {

namespace {

// The positions of a binary little-endian PLY whose first element is a vertex element of
// fixed-size rows (no list property) with x, y and z, read straight from its rows in parallel;
// nullopt for any other file, which the general reader then reads (and reports on). The
// general reader keeps every property as a column of doubles first: for a 19.7 M-point ground
// truth (x y z float64, nx ny nz float32) 944 MB of columns and 2.2 s, where the view server
// needs only the positions.
std::optional<std::vector<Eigen::Vector3d>> binaryPlyPositions(const std::string& bytes,
                                                               const std::string& path) {
    const io_detail::PlyHeader header = io_detail::parsePlyHeader(path, bytes);
    if (header.format != io_detail::PlyFormat::BinaryLittleEndian || header.elements.empty())
        return std::nullopt;
    const io_detail::PlyElement& vertex = header.elements.front();
    if (vertex.name != "vertex") return std::nullopt;
    std::size_t stride = 0;
    std::size_t offset[3] = {0, 0, 0};
    io_detail::PlyType type[3] = {};
    int found = 0;
    for (const auto& property : vertex.properties) {
        if (property.is_list) return std::nullopt;
        for (int a = 0; a < 3; ++a) {
            if (property.name == std::string(1, "xyz"[a])) {
                offset[a] = stride;
                type[a] = property.type;
                found |= 1 << a;
            }
        }
        stride += io_detail::plySizeOf(property.type);
    }
    if (found != 7 || stride == 0 || bytes.size() < header.body_offset) return std::nullopt;
    // A body shorter than its rows (or a count so large it overflows) is the general reader's
    // to report.
    if (vertex.count > (bytes.size() - header.body_offset) / stride) return std::nullopt;
    std::vector<Eigen::Vector3d> points(vertex.count);
    const char* body = bytes.data() + header.body_offset;
    tbb::parallel_for(std::size_t{0}, vertex.count, [&](std::size_t i) {
        const char* row = body + i * stride;
        for (int a = 0; a < 3; ++a) points[i][a] = io_detail::plyDecode(type[a], row + offset[a]);
    });
    return points;
}

}  // namespace

void writePointCloudPly(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>* normals,
                        const std::map<std::string, std::vector<double>>* attributes) {
    io_detail::writeBinaryPly(path, io_detail::PlyVertices{points, normals, attributes}, nullptr);
}

std::vector<Eigen::Vector3d> readPointCloud(const std::string& path) {
    if (io_detail::extensionOf(path) == ".ply") {
        const std::string bytes = io_detail::readFileBytes(path);
        if (auto points = binaryPlyPositions(bytes, path)) {
            // The checks every reader applies (at least one point; non-finite ones dropped).
            Scan scan;
            scan.points = std::move(*points);
            io_detail::dropNonFinitePoints(scan, path);
            return std::move(scan.points);
        }
        return parsePlyScan(bytes, path).points;
    }
    return readScanFile(path).points;
}

}  // namespace lidarmesh
