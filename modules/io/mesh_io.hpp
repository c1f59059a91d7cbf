#pragma once
// Triangle meshes as PLY.

#include <string>

#include "core/triangle_mesh.hpp"

namespace lidarmesh {

// Binary little-endian PLY: vertex x y z as float64 (a km-scale map keeps mm precision),
// nx ny nz as float32 when the mesh has vertex normals, one float32 property per
// vertex_attributes entry (named by its key), and faces as "list uchar int vertex_indices".
// Triangle normals are not stored (recompute them with computeTriangleNormals()). Written
// atomically; DataError for an invalid mesh or a write failure.
void writePly(const std::string& path, const TriangleMesh& mesh);

// Any PLY with a vertex element (x y z): ASCII or binary, any scalar types. nx ny nz become
// vertex normals, every other vertex property a vertex attribute; faces (vertex_indices or
// vertex_index) with more than three corners are split into a fan. Attributes written by
// writePly read back exactly as their float32 values. DataError for a bad or truncated file.
TriangleMesh readPly(const std::string& path);
// The same for the bytes of a PLY file (what readPly reads); `path` names it in messages.
TriangleMesh parsePly(const std::string& bytes, const std::string& path);

}  // namespace lidarmesh
