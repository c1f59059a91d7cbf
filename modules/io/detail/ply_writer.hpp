#pragma once
// The binary PLY that lidarmesh writes for meshes and point clouds:
//
//   format binary_little_endian 1.0
//   element vertex N:  double x y z, float nx ny nz (if normals), float <name> per attribute
//   element face M:    list uchar int vertex_indices (meshes only)
//
// Positions are float64 so a km-scale map keeps sub-millimetre precision; normals and
// attributes are float32, which is their precision anyway.

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh::io_detail {

struct PlyVertices {
    const std::vector<Eigen::Vector3d>& positions;
    const std::vector<Eigen::Vector3d>* normals = nullptr;                   // or one per vertex
    const std::map<std::string, std::vector<double>>* attributes = nullptr;  // each one per vertex
};

// The header of that PLY: `vertices` vertices with nx ny nz if `normals`, one float property
// per name in `attributes`, and a face element of `faces` triangles if given.
void writePlyHeader(std::ostream& out, std::size_t vertices, bool normals,
                    const std::vector<std::string>& attributes, std::optional<std::size_t> faces);

// DataError naming the file if `name` cannot be a PLY vertex property name.
void checkPlyAttributeName(const std::string& path, const std::string& name);

// Writes `path` atomically; `triangles` null writes no face element. DataError naming the
// file for mismatched array lengths, attribute names that are not PLY property names, or a
// write failure.
void writeBinaryPly(const std::string& path, const PlyVertices& vertices,
                    const std::vector<Eigen::Vector3i>* triangles);

}  // namespace lidarmesh::io_detail
