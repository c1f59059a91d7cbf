// PCL's bundled PoissonRecon (pcl::poisson, Kazhdan et al. 2006), driven step by step in the
// order pcl::Poisson::execute() drives it, with pcl::Poisson's defaults, so the mesh is the
// one pcl::Poisson returns (tested bit for bit, poisson_pcl_test.cpp). Driving it here, rather
// than through pcl::Poisson, leaves out three costs of PCL 1.13 that change no output:
//  - BSplineData::clearDotTables() frees nothing unless its flags include VV_DOT_FLAG, so the
//    derivative table SetLaplacianConstraints() made is lost when LaplacianMatrixIteration()
//    makes its own: (2^(depth+1) - 1)^2 floats a solve, 16.8 MB at depth 10, never freed
//    (puma.yaml solves after every scan: 4.5 GB over 300 scans). It is freed in between.
//  - The octree's nodes live in a static allocator that pcl::Poisson resets only when the
//    next solve starts, so the last window's octree (about 100 MB at depth 10) stayed
//    allocated between solves. It is reset as soon as the mesh is out.
//  - pcl::Poisson (SurfaceReconstruction) builds a kd-tree of its input that the solver never
//    reads, and hands triangles out as one heap-allocated vector each.
// It returns no densities: poisson_mesher.cpp counts the input points near each vertex
// instead. Its diagnostics on stdout are silenced (silenced_stdout.hpp); its warnings on
// stderr are left alone.
// PoissonRecon's templates (and the standard library's with them) are instantiated in this
// file, so GCC's flow analysis, which runs after inlining, reports findings in their code;
// they are PCL's, not ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wnonnull"
#endif

#include <algorithm>
#include <mutex>
#include <thread>
#include <utility>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
// PoissonRecon's headers need one another in this order (pcl/surface/impl/poisson.hpp's).
#include <pcl/surface/3rdparty/poisson4/octree_poisson.h>

#include <pcl/surface/3rdparty/poisson4/sparse_matrix.h>

#include <pcl/surface/3rdparty/poisson4/function_data.h>

#include <pcl/surface/3rdparty/poisson4/ppolynomial.h>

#include <pcl/surface/3rdparty/poisson4/multi_grid_octree_data.h>

#include <pcl/surface/3rdparty/poisson4/geometry.h>

#include "meshing/detail/poisson_backends.hpp"
#include "meshing/detail/silenced_stdout.hpp"

namespace lidarmesh::meshing_detail {

namespace {

namespace pr = pcl::poisson;

// pcl::Poisson's defaults (its constructor, pcl/surface/impl/poisson.hpp).
constexpr int kDegree = 2;  // B-spline degree of the basis functions
constexpr int kMinDepth = 5;
constexpr float kSamplesPerNode = 1.0f;
constexpr float kPointWeight = 4.0f;  // screening weight of the point constraints
constexpr int kMinIterations = 8;
constexpr double kSolverAccuracy = 1e-3;
constexpr int kAllocatorBlock = 1 << 12;  // octree nodes a block, as pcl::Poisson allocates

// The solver keeps its octree nodes and matrix rows in static allocators: one solve at a time
// in a process (pcl::Poisson is no different, but says nothing).
std::mutex solve_mutex;

pcl::PointCloud<pcl::PointNormal>::Ptr pclCloud(const PointCloud& points) {
    pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
    cloud->resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto& p = (*cloud)[i];
        p.x = static_cast<float>(points.points[i].x());
        p.y = static_cast<float>(points.points[i].y());
        p.z = static_cast<float>(points.points[i].z());
        p.normal_x = static_cast<float>(points.normals[i].x());
        p.normal_y = static_cast<float>(points.normals[i].y());
        p.normal_z = static_cast<float>(points.normals[i].z());
    }
    return cloud;
}

// The solver's vertices are in its unit cube: back by its scale and centre, in float as
// pcl::Poisson computes them.
Eigen::Vector3d fromUnitCube(const pr::Point3D<float>& p, float scale,
                             const pr::Point3D<float>& centre) {
    const float x = p.coords[0] * scale + centre.coords[0];
    const float y = p.coords[1] * scale + centre.coords[1];
    const float z = p.coords[2] * scale + centre.coords[2];
    return {x, y, z};
}

TriangleMesh toMesh(pr::CoredVectorMeshData& solved, float scale,
                    const pr::Point3D<float>& centre) {
    TriangleMesh out;
    const int in_core = static_cast<int>(solved.inCorePoints.size());
    out.vertices.reserve(static_cast<std::size_t>(in_core + solved.outOfCorePointCount()));
    for (const auto& p : solved.inCorePoints)
        out.vertices.push_back(fromUnitCube(p, scale, centre));
    for (int i = solved.outOfCorePointCount(); i > 0; --i) {
        pr::Point3D<float> p;
        solved.nextOutOfCorePoint(p);
        out.vertices.push_back(fromUnitCube(p, scale, centre));
    }
    const int polygons = solved.polygonCount();
    out.triangles.reserve(static_cast<std::size_t>(polygons));
    std::vector<pr::CoredVertexIndex> polygon;
    std::vector<int> ids;
    for (int k = 0; k < polygons; ++k) {
        solved.nextPolygon(polygon);
        ids.clear();
        for (const auto& v : polygon) ids.push_back(v.inCore ? v.idx : v.idx + in_core);
        // Triangles, unless the solver hands out a polygon: then a fan.
        for (std::size_t j = 1; j + 1 < ids.size(); ++j) {
            out.triangles.emplace_back(ids[0], ids[j], ids[j + 1]);
        }
    }
    return out;
}

}  // namespace

TriangleMesh poissonPcl(PointCloud&& points, const PoissonMesher::Config& config) {
    auto cloud = pclCloud(points);
    points = PointCloud{};
    const std::lock_guard<std::mutex> lock(solve_mutex);
    pr::CoredVectorMeshData solved;
    pr::Point3D<float> centre;
    centre.coords[0] = centre.coords[1] = centre.coords[2] = 0.0f;
    float scale = 1.0f;
    {
        const SilencedStdout quiet;
        pr::TreeNodeData::UseIndex = 1;
        pr::TreeOctNode::SetAllocator(kAllocatorBlock);
        pr::Octree<kDegree> tree;
        tree.threads = config.threads > 0
                           ? config.threads
                           : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
        // pcl::Poisson raises both divides to the minimum depth (with a warning).
        const int solver_divide = std::max(config.solver_divide, kMinDepth);
        const int iso_divide = std::max(config.iso_divide, kMinDepth);
        tree.setBSplineData(config.depth, pr::Real(1.0 / (1 << config.depth)), true);
        // The octree holds what it needs of the points: the cloud goes with this call.
        tree.setTree<pcl::PointNormal>(std::move(cloud), config.depth, kMinDepth, config.depth - 2,
                                       kSamplesPerNode, static_cast<float>(config.scale), centre,
                                       scale, /*useConfidence=*/0, kPointWeight,
                                       /*adaptiveWeights=*/true);
        tree.ClipTree();
        tree.finalize();
        tree.RefineBoundary(iso_divide);
        tree.SetLaplacianConstraints();
        // SetLaplacianConstraints() leaves its derivative table allocated, and the next
        // setDotTables() would overwrite it without freeing it (see the top of this file).
        delete[] tree.fData.dvDotTable;
        tree.fData.dvDotTable = nullptr;
        tree.LaplacianMatrixIteration(solver_divide, /*showResidual=*/false, kMinIterations,
                                      kSolverAccuracy);
        const pr::Real iso_value = tree.GetIsoValue();
        tree.GetMCIsoTriangles(iso_value, iso_divide, &solved, /*fullDepthIso=*/0,
                               /*nonLinearFit=*/1, /*addBarycenter=*/true,
                               /*polygonMesh=*/false);
    }
    // The octree's destructor leaves the nodes to the allocator: free them now, and allocate
    // nodes one by one again until the next solve sets the allocator up.
    pr::TreeOctNode::internalAllocator.reset();
    pr::TreeOctNode::SetAllocator(0);
    return toMesh(solved, scale, centre);
}

}  // namespace lidarmesh::meshing_detail
