#include "io/ply_mesh_stream.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/binary.hpp"
#include "io/detail/ply_writer.hpp"

namespace lidarmesh {

PlyMeshStreamWriter::PlyMeshStreamWriter(const std::string& path, std::size_t vertices,
                                         std::size_t faces,
                                         const std::vector<std::string>& attributes)
    : path_(path), vertices_(vertices), faces_(faces), attributes_(attributes.size()) {
    for (const auto& name : attributes) io_detail::checkPlyAttributeName(path, name);
    file_ = std::make_unique<AtomicFile>(path);
    io_detail::writePlyHeader(file_->stream(), vertices, false, attributes, faces);
    out_ = std::make_unique<io_detail::BinaryWriter>(file_->stream());
}

PlyMeshStreamWriter::~PlyMeshStreamWriter() = default;

void PlyMeshStreamWriter::vertex(const Eigen::Vector3d& position, const float* attributes) {
    if (written_vertices_ == vertices_ || written_faces_ > 0) {
        throw DataError(path_ + ": more vertices than the " + std::to_string(vertices_) +
                        " announced, or a vertex after a face");
    }
    for (int k = 0; k < 3; ++k) out_->put(position[k]);
    for (std::size_t a = 0; a < attributes_; ++a) out_->put(attributes[a]);
    ++written_vertices_;
}

void PlyMeshStreamWriter::face(std::int32_t a, std::int32_t b, std::int32_t c) {
    if (written_vertices_ != vertices_ || written_faces_ == faces_) {
        throw DataError(path_ + ": a face before the " + std::to_string(vertices_) +
                        " vertices announced, or more than " + std::to_string(faces_) + " faces");
    }
    const auto n = static_cast<std::int64_t>(vertices_);
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) {
        throw DataError(path_ + ": face " + std::to_string(written_faces_) +
                        " refers to a vertex outside [0, " + std::to_string(vertices_) + ")");
    }
    out_->put(std::uint8_t{3});
    out_->put(a);
    out_->put(b);
    out_->put(c);
    ++written_faces_;
}

void PlyMeshStreamWriter::commit() {
    if (written_vertices_ != vertices_ || written_faces_ != faces_) {
        throw DataError(path_ + ": " + std::to_string(written_vertices_) + " vertices and " +
                        std::to_string(written_faces_) + " faces written, but " +
                        std::to_string(vertices_) + " and " + std::to_string(faces_) +
                        " announced");
    }
    out_->flush();
    out_.reset();
    file_->commit();
}

}  // namespace lidarmesh
