#pragma once
// The two Poisson implementations behind mesher: {type: poisson}. Both take points with unit
// normals, centred near the origin (float precision inside the solvers), and return vertices
// and triangles; Open3D's also the "density" attribute. poisson_mesher.cpp does the rest.
// Each consumes its points: they are freed once the solver has its own copy, so three copies
// of a window (the caller's, these, the solver's) do not sit under the solver's peak.

#include "core/point_cloud.hpp"
#include "core/triangle_mesh.hpp"
#include "meshing/poisson_mesher.hpp"

namespace lidarmesh::meshing_detail {

TriangleMesh poissonOpen3d(PointCloud&& points, const PoissonMesher::Config& config);
TriangleMesh poissonPcl(PointCloud&& points, const PoissonMesher::Config& config);

// The edge of a finest-level octree cell: the bounding cube of the points, times `scale`,
// over 2^depth.
double finestCell(const PointCloud& points, const PoissonMesher::Config& config);

}  // namespace lidarmesh::meshing_detail
