#pragma once
// The samples of a mesh's surface on which the decimation's error is measured
// (fusion/mesh_decimation.hpp): its vertices, the midpoint of each edge (once, though two
// triangles share it) and each triangle's centroid; and the farthest of them from another mesh.
//
// A simplification keeps the input's own vertices, and most of its triangles and edges where it
// collapsed nothing: samples on those lie on both meshes, at distance 0, and cannot raise the
// largest distance. `MeshParts` lists a mesh's triangles and edges (by vertex index, winding
// left out) so that such samples are left out of the search, which gives the same largest
// distance with a fraction of the queries.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "fusion/detail/surface_index.hpp"

namespace lidarmesh::fusion_detail {

// A mesh's triangles and edges as sorted keys of their vertex indices (the triangles only for
// meshes of fewer than 2^21 vertices: fits()).
class MeshParts {
public:
    explicit MeshParts(const TriangleMesh& mesh);
    const std::vector<std::uint64_t>& triangles() const { return triangles_; }
    const std::vector<std::uint64_t>& edges() const { return edges_; }
    // The vertex indices of a key, smallest first.
    static Eigen::Vector3i triangleVertices(std::uint64_t key);
    static std::pair<int, int> edgeVertices(std::uint64_t key);
    // Whether MeshParts can key a mesh of this many vertices.
    static bool fits(std::size_t vertices);

private:
    std::vector<std::uint64_t> triangles_, edges_;
};

// The samples of `from` that may lie off `other`: every one if `other` is null; otherwise
// those of `from` not shared with it, where the two meshes index the same vertices
// (`from_vertex_shared[v]`: vertex v of `from` is one of `other`'s; empty: none is) and both
// fit().
std::vector<Eigen::Vector3d> surfaceSamples(const TriangleMesh& from, const MeshParts& from_parts,
                                            const MeshParts* other,
                                            const std::vector<bool>& from_vertex_shared);

// The index of `to`'s triangles for queries within `limit` inside [lo, hi], its cells twice
// the triangles' median extent (of their boxes), or 2 limit if that is larger: a 10 cm mesh
// then tests a few triangles a sample instead of the ~100 of a 0.5 m cell, and a decimated one
// with metre-long triangles is not filed under hundreds of cells each. Twice rather than once
// the extent files each triangle under fewer cells: the decimation 5 % faster (3x: no faster).
SurfaceIndex distanceIndex(const TriangleMesh& to, double limit, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi);

// The largest distance from a sample to the surface `index` files, or +infinity if one is
// farther than the index's distance (the search stops there); 0 without samples.
double farthestSample(const std::vector<Eigen::Vector3d>& samples, const SurfaceIndex& index);

}  // namespace lidarmesh::fusion_detail
