#pragma once
// A mesh PLY written piece by piece, for a mesh that is never in memory at once (a map's
// global mesh kept as tiles on disk): the same file as writePly (mesh_io.hpp) writes, with
// the vertex and face counts given up front, then every vertex, then every face. Written
// atomically: the file appears on commit() only, and only if exactly the announced counts
// were written.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

class AtomicFile;
namespace io_detail {
class BinaryWriter;
}

class PlyMeshStreamWriter {
public:
    // DataError naming the file if it cannot be created or an attribute name is not a PLY
    // property name. The mesh has no vertex normals; one float32 value a vertex per attribute.
    PlyMeshStreamWriter(const std::string& path, std::size_t vertices, std::size_t faces,
                        const std::vector<std::string>& attributes);
    ~PlyMeshStreamWriter();

    // `attributes` holds one value per attribute name, in the constructor's order.
    void vertex(const Eigen::Vector3d& position, const float* attributes);
    // After the last vertex.
    void face(std::int32_t a, std::int32_t b, std::int32_t c);
    // DataError naming the file if fewer or more vertices or faces than announced were
    // written, or if a write failed.
    void commit();

private:
    std::string path_;
    std::size_t vertices_, faces_, attributes_;
    std::size_t written_vertices_ = 0, written_faces_ = 0;
    std::unique_ptr<AtomicFile> file_;
    std::unique_ptr<io_detail::BinaryWriter> out_;
};

}  // namespace lidarmesh
