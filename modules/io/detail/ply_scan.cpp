#include "io/detail/ply_reader.hpp"
#include "io/detail/ply_vertices.hpp"
#include "io/detail/scan_readers.hpp"

namespace lidarmesh::io_detail {

// PLY scans go through our own parser rather than PCL's: it keeps float64 coordinates (PCL's
// PointXYZ is float32), reads the files writePointCloudPly writes, and is the one the mesh
// reader uses, so there is one PLY reader to trust.
Scan plyScan(const std::string& bytes, const std::string& path) {
    const PlyData ply = parsePlyData(bytes, path);
    const PlyElement& vertex = vertexElement(path, ply);
    Scan scan;
    scan.points = plyPositions(vertex);
    scan.normals = plyNormals(vertex);
    if (vertex.has("intensity")) {
        const auto& values = vertex.scalars.at("intensity");
        scan.intensities.assign(values.begin(), values.end());
    }
    return scan;
}

}  // namespace lidarmesh::io_detail
