#pragma once
// The vertex element of a parsed PLY, as used by both the mesh and the scan readers.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/detail/ply_reader.hpp"

namespace lidarmesh::io_detail {

// The "vertex" element with x y z; DataError naming the file otherwise.
const PlyElement& vertexElement(const std::string& path, const PlyData& ply);

std::vector<Eigen::Vector3d> plyPositions(const PlyElement& vertex);
// nx ny nz, or empty when the element does not have all three.
std::vector<Eigen::Vector3d> plyNormals(const PlyElement& vertex);

// x y z nx ny nz: the properties that are not attributes.
bool isPositionOrNormal(const std::string& property);

}  // namespace lidarmesh::io_detail
