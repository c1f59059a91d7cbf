#include "io/detail/ply_vertices.hpp"

#include "core/error.hpp"

namespace lidarmesh::io_detail {

namespace {
std::vector<Eigen::Vector3d> columns(const PlyElement& e, const char* a, const char* b,
                                     const char* c) {
    const auto& xs = e.scalars.at(a);
    const auto& ys = e.scalars.at(b);
    const auto& zs = e.scalars.at(c);
    std::vector<Eigen::Vector3d> out(e.count);
    for (std::size_t i = 0; i < e.count; ++i) out[i] = Eigen::Vector3d(xs[i], ys[i], zs[i]);
    return out;
}
}  // namespace

const PlyElement& vertexElement(const std::string& path, const PlyData& ply) {
    const PlyElement* vertex = ply.find("vertex");
    if (!vertex) throw DataError(path + ": the PLY file has no 'vertex' element");
    if (!vertex->has("x") || !vertex->has("y") || !vertex->has("z")) {
        throw DataError(path + ": the vertex element lacks one of the properties x, y, z");
    }
    return *vertex;
}

std::vector<Eigen::Vector3d> plyPositions(const PlyElement& vertex) {
    return columns(vertex, "x", "y", "z");
}

std::vector<Eigen::Vector3d> plyNormals(const PlyElement& vertex) {
    if (!vertex.has("nx") || !vertex.has("ny") || !vertex.has("nz")) return {};
    return columns(vertex, "nx", "ny", "nz");
}

bool isPositionOrNormal(const std::string& property) {
    return property == "x" || property == "y" || property == "z" || property == "nx" ||
           property == "ny" || property == "nz";
}

}  // namespace lidarmesh::io_detail
