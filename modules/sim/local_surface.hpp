#pragma once
// The world's static surface around a point, finely subdivided: a stand-in for a reconstructed
// local mesh (as dense as a Poisson mesh of the last scans) for the tests and benchmarks of the
// mesh associations, without running a mesher. The world mesh itself has few, large triangles,
// so "the nearest vertex" (PUMA's NN association) would be meaningless on it.

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::sim {

// Triangles of `world` within `radius` of `centre`, split at their edge midpoints until no edge
// is longer than `max_edge`; with triangle and vertex normals.
TriangleMesh localSurface(const TriangleMesh& world, const Eigen::Vector3d& centre, double radius,
                          double max_edge);

}  // namespace lidarmesh::sim
