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
//    reads, and keeps and hands out each triangle as a heap-allocated vector of its own
//    (TriangleSink below keeps index triples).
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
#include <utility>

#include <omp.h>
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

// Where the solver puts its iso-surface. pcl::poisson::CoredVectorMeshData keeps each polygon
// as a vector of its own (about 40 B and a heap allocation a triangle, and the outer vector's
// growth on top); this keeps index triples, 12 B a triangle. A polygon is kept as its fan of
// triangles (the solver makes triangles when asked for no polygons: addBarycenter splits the
// rest). Indices as the solver gives them: an out-of-core vertex k as -(k + 1).
class TriangleSink final : public pr::CoredMeshData {
public:
    void resetIterator() override { next_point_ = next_triangle_ = 0; }
    int addOutOfCorePoint(const pr::Point3D<float>& p) override {
        out_of_core_.push_back(p);
        return static_cast<int>(out_of_core_.size()) - 1;
    }
    int addPolygon(const std::vector<pr::CoredVertexIndex>& polygon) override {
        for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
            triangles_.emplace_back(coded(polygon[0]), coded(polygon[j]), coded(polygon[j + 1]));
        }
        return static_cast<int>(triangles_.size()) - 1;
    }
    int nextOutOfCorePoint(pr::Point3D<float>& p) override {
        if (next_point_ >= out_of_core_.size()) return 0;
        p = out_of_core_[next_point_++];
        return 1;
    }
    int nextPolygon(std::vector<pr::CoredVertexIndex>& polygon) override {
        if (next_triangle_ >= triangles_.size()) return 0;
        const Eigen::Vector3i& t = triangles_[next_triangle_++];
        polygon.resize(3);
        for (int k = 0; k < 3; ++k) {
            polygon[k].inCore = t[k] >= 0;
            polygon[k].idx = t[k] >= 0 ? t[k] : -t[k] - 1;
        }
        return 1;
    }
    int outOfCorePointCount() override { return static_cast<int>(out_of_core_.size()); }
    int polygonCount() override { return static_cast<int>(triangles_.size()); }

    // The mesh, back from the solver's unit cube by its scale and centre; out-of-core vertices
    // follow the in-core ones, as pcl::Poisson numbers them.
    TriangleMesh mesh(float scale, const pr::Point3D<float>& centre) const {
        TriangleMesh out;
        const int in_core = static_cast<int>(inCorePoints.size());
        out.vertices.reserve(inCorePoints.size() + out_of_core_.size());
        for (const auto& p : inCorePoints) out.vertices.push_back(fromUnitCube(p, scale, centre));
        for (const auto& p : out_of_core_) out.vertices.push_back(fromUnitCube(p, scale, centre));
        out.triangles.reserve(triangles_.size());
        for (const Eigen::Vector3i& t : triangles_) {
            out.triangles.push_back(
                t.unaryExpr([in_core](int i) { return i >= 0 ? i : in_core - i - 1; }));
        }
        return out;
    }

private:
    static int coded(const pr::CoredVertexIndex& v) { return v.inCore ? v.idx : -v.idx - 1; }

    std::vector<pr::Point3D<float>> out_of_core_;
    std::vector<Eigen::Vector3i> triangles_;
    std::size_t next_point_ = 0;
    std::size_t next_triangle_ = 0;
};

}  // namespace

TriangleMesh poissonPcl(PointCloud&& points, const PoissonMesher::Config& config) {
    auto cloud = pclCloud(points);
    points = PointCloud{};
    const std::lock_guard<std::mutex> lock(solve_mutex);
    TriangleSink solved;
    pr::Point3D<float> centre;
    centre.coords[0] = centre.coords[1] = centre.coords[2] = 0.0f;
    float scale = 1.0f;
    {
        const SilencedStdout quiet;
        pr::TreeNodeData::UseIndex = 1;
        pr::TreeOctNode::SetAllocator(kAllocatorBlock);
        pr::Octree<kDegree> tree;
        // 0: OpenMP's own default, all cores unless OMP_NUM_THREADS says otherwise (as Open3D's
        // backend does with its -1).
        tree.threads = config.threads > 0 ? config.threads : std::max(1, omp_get_max_threads());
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
        // addBarycenter: pcl::Poisson's manifold_ (true); polygonMesh: its output_polygons_.
        tree.GetMCIsoTriangles(iso_value, iso_divide, &solved, /*fullDepthIso=*/0,
                               /*nonLinearFit=*/1, /*addBarycenter=*/true,
                               /*polygonMesh=*/false);
    }
    // The octree's destructor leaves the nodes to the allocator: free them now, and allocate
    // nodes one by one again until the next solve sets the allocator up.
    pr::TreeOctNode::internalAllocator.reset();
    pr::TreeOctNode::SetAllocator(0);
    return solved.mesh(scale, centre);
}

}  // namespace lidarmesh::meshing_detail
