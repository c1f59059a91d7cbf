#include "io/mesh_io.hpp"

#include <cmath>

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/detail/ply_reader.hpp"
#include "io/detail/ply_vertices.hpp"
#include "io/detail/ply_writer.hpp"
#include "io/detail/text_rows.hpp"

namespace lidarmesh {

namespace {

// Faces as triangles; a polygon (v0, v1, ..., vk) becomes the fan (v0, vi, vi+1).
std::vector<Eigen::Vector3i> readFaces(const std::string& path, const io_detail::PlyElement& face,
                                       std::size_t vertices) {
    const io_detail::PlyList* list = nullptr;
    for (const char* name : {"vertex_indices", "vertex_index"}) {
        const auto it = face.lists.find(name);
        if (it != face.lists.end()) list = &it->second;
    }
    if (!list) {
        throw DataError(path +
                        ": the face element has no 'vertex_indices' (or 'vertex_index') "
                        "list property");
    }
    std::vector<Eigen::Vector3i> triangles;
    triangles.reserve(face.count);
    for (std::size_t i = 0; i < face.count; ++i) {
        const std::size_t begin = list->offsets[i];
        const std::size_t corners = list->offsets[i + 1] - begin;
        if (corners < 3) {
            throw DataError(path + ": face " + std::to_string(i) + " has " +
                            std::to_string(corners) + " vertices; a face needs at least 3");
        }
        // Checked here, before the cast to int, which would be undefined for a huge value or
        // NaN (an ASCII "nan", a float list type); written so that NaN fails the test.
        for (std::size_t k = 0; k < corners; ++k) {
            const double index = list->values[begin + k];
            if (!(index >= 0.0 && index < static_cast<double>(vertices)) ||
                index != std::floor(index)) {
                throw DataError(path + ": face " + std::to_string(i) + " references vertex " +
                                io_detail::formatExact(index) + "; valid indices are integers " +
                                (vertices == 0 ? std::string("(none: there are no vertices)")
                                               : "0.." + std::to_string(vertices - 1)));
            }
        }
        const auto at = [&](std::size_t k) { return static_cast<int>(list->values[begin + k]); };
        for (std::size_t k = 1; k + 1 < corners; ++k)
            triangles.emplace_back(at(0), at(k), at(k + 1));
    }
    return triangles;
}

}  // namespace

void writePly(const std::string& path, const TriangleMesh& mesh) {
    mesh.validate(path);
    const io_detail::PlyVertices vertices{
        mesh.vertices, mesh.vertex_normals.empty() ? nullptr : &mesh.vertex_normals,
        mesh.vertex_attributes.empty() ? nullptr : &mesh.vertex_attributes};
    io_detail::writeBinaryPly(path, vertices, &mesh.triangles);
}

TriangleMesh readPly(const std::string& path) {
    return parsePly(io_detail::readFileBytes(path), path);
}

TriangleMesh parsePly(const std::string& bytes, const std::string& path) {
    const io_detail::PlyData ply = io_detail::parsePlyData(bytes, path);
    const io_detail::PlyElement& vertex = io_detail::vertexElement(path, ply);
    TriangleMesh mesh;
    mesh.vertices = io_detail::plyPositions(vertex);
    mesh.vertex_normals = io_detail::plyNormals(vertex);
    for (const auto& [name, values] : vertex.scalars) {
        if (!io_detail::isPositionOrNormal(name)) mesh.vertex_attributes[name] = values;
    }
    if (const io_detail::PlyElement* face = ply.find("face")) {
        mesh.triangles = readFaces(path, *face, mesh.vertices.size());
    }
    mesh.validate(path);
    return mesh;
}

}  // namespace lidarmesh
