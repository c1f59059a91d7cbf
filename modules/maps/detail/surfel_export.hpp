#pragma once
// The surfel map's exports: discs meshed for viewing, and a PLY with radius and stability.

#include <string>
#include <vector>

#include "core/triangle_mesh.hpp"
#include "maps/surfel_map.hpp"

namespace lidarmesh::maps_detail {

// Each surfel as a fan of `segments` triangles (its centre and a ring of its radius), wound
// so that the triangle normals are the surfel's.
TriangleMesh surfelDiscs(const std::vector<Surfel>& surfels, int segments);

// Binary little-endian PLY, one vertex per surfel: float x y z nx ny nz radius log_odds,
// int created updated. DataError if the file cannot be written.
void writeSurfelPly(const std::string& path, const std::vector<Surfel>& surfels);

}  // namespace lidarmesh::maps_detail
