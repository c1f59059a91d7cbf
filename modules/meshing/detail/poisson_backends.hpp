#pragma once
// The two Poisson implementations behind mesher: {type: poisson}. Both take points with unit
// normals, centred near the origin (float precision inside the solvers), and return vertices
// and triangles; Open3D's also the "density" attribute. poisson_mesher.cpp does the rest.

#include "core/point_cloud.hpp"
#include "core/triangle_mesh.hpp"
#include "meshing/poisson_mesher.hpp"

namespace lidarmesh::meshing_detail {

TriangleMesh poissonOpen3d(const PointCloud& points, const PoissonMesher::Config& config);
TriangleMesh poissonPcl(const PointCloud& points, const PoissonMesher::Config& config);

// The edge of a finest-level octree cell: the bounding cube of the points, times `scale`,
// over 2^depth.
double finestCell(const PointCloud& points, const PoissonMesher::Config& config);

}  // namespace lidarmesh::meshing_detail
