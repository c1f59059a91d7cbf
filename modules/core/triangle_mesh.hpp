#pragma once
// An indexed triangle mesh with optional normals and named per-vertex attributes
// (e.g. "density" from Poisson, "observations" from PPM).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lidarmesh {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;
    std::vector<Eigen::Vector3d> vertex_normals;                   // empty, or one per vertex
    std::vector<Eigen::Vector3d> triangle_normals;                 // empty, or one per triangle
    std::map<std::string, std::vector<double>> vertex_attributes;  // each one value per vertex

    bool empty() const { return triangles.empty(); }
    bool hasAttribute(const std::string& name) const { return vertex_attributes.count(name) > 0; }

    // Unit face normals from the winding (v1 - v0) x (v2 - v0); vertex normals as the
    // area-weighted mean of the adjacent faces.
    void computeTriangleNormals();
    void computeVertexNormals();
    // computeVertexNormals of the vertices from `first_vertex` on, from the triangles from
    // `first_triangle` on (which must index only those): a part appended to the mesh gets the
    // normals it had on its own, the earlier vertices keep theirs.
    void computeVertexNormals(std::size_t first_vertex, std::size_t first_triangle);

    // Keep the vertices whose flag is true, with the triangles whose three vertices are kept;
    // re-indexes triangles and compacts every per-vertex array.
    void keepVertices(const std::vector<bool>& keep);
    // Drop vertices no triangle references.
    void removeUnreferencedVertices();
    // Append another mesh (attributes missing on either side are filled with 0).
    void append(const TriangleMesh& other);

    // Bytes of the mesh as stored: vertices, triangles, normals and attributes.
    std::size_t memoryBytes() const;
    // Throws lidarmesh::DataError naming `what` if an index is out of range or an array's
    // length does not match.
    void validate(const std::string& what) const;
};

}  // namespace lidarmesh
