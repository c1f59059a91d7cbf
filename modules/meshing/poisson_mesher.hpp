#pragma once
// mesher: {type: poisson} - screened Poisson surface reconstruction (Kazhdan and Hoppe 2013)
// of a local map, PUMA's mesher (Vizzo et al. 2021, Sec. III-C). Every vertex carries a
// "density" attribute for the pruner, by `density`:
//   octree:  the octree sample density at the vertex, which Open3D's PoissonRecon port
//            returns (what PUMA's reference code prunes on); backend open3d only;
//   support: the number of input points within density_radius of the vertex (a kd-tree
//            count); a vertex with none gets minus its distance to the nearest input point.
//            Either backend: pcl::Poisson returns no densities, so it needs this.
// Triangle normals are computed, so the mesh can be a ray-casting target as it is.

#include <string>
#include <vector>

#include "meshing/mesher.hpp"

namespace lidarmesh {

class PoissonMesher : public Mesher {
public:
    struct Config : lidarmesh::Config<Config> {
        std::string backend = "open3d";
        std::string density = "octree";
        int depth = 10;           // octree depth: a grid of at most 2^depth cells per side
        double scale = 1.1;       // reconstruction cube / bounding cube of the samples
        bool linear_fit = false;  // open3d: place iso-vertices by linear interpolation
        // 1 by default: bit-reproducible meshes (Open3D's multi-threaded solver differs by a
        // triangle or two from run to run), and no OpenMP threads spinning against the
        // odometry's TBB threads when meshing runs in the background. 0 = OpenMP's default:
        // all cores, or OMP_NUM_THREADS.
        int threads = 1;
        // density support: radius of the count [m]; 0 = two cells of the finest octree level.
        double density_radius = 0.0;
        // Drop vertices farther than this from every input point [m], with their triangles;
        // 0 keeps them (the reference). Removes Poisson's extrapolated membranes outright.
        double max_distance = 0.0;
        // pcl: the depths from which PoissonRecon solves the Laplacian and extracts the
        // iso-surface block by block (Kazhdan et al. 2006, Sec. 6), which bounds the memory of
        // those steps at the cost of some time; PCL's defaults.
        int solver_divide = 8;
        int iso_divide = 8;
        template <class V>
        void fields(V& v) {
            v("backend", backend, Choices{"open3d", "pcl"}, "Poisson implementation");
            v("density", density, Choices{"octree", "support"},
              "vertex density: octree sample density (open3d) or input points nearby");
            v("depth", depth, "octree depth (PUMA: 10)");
            v("scale", scale, "reconstruction cube / bounding cube of the points");
            v("linear_fit", linear_fit, "open3d: linear interpolation of iso-vertices");
            v("threads", threads,
              "OpenMP threads, 0 = all cores or OMP_NUM_THREADS (not bit-reproducible)");
            v("density_radius", density_radius,
              "density support: count radius [m], 0 = 2 finest cells");
            v("max_distance", max_distance,
              "drop vertices farther than this from the input points [m], 0 = keep all");
            v("solver_divide", solver_divide, "pcl: depth of the block Gauss-Seidel solver");
            v("iso_divide", iso_divide, "pcl: depth of the block iso-surface extraction");
        }
        void validate(const ConfigNode& node) const {
            require(depth >= 1 && depth <= 16, node, "depth", "in [1, 16]", depth);
            require(scale >= 1.0, node, "scale", ">= 1", scale);
            require(threads >= 0, node, "threads", ">= 0", threads);
            require(density_radius >= 0.0, node, "density_radius", ">= 0", density_radius);
            require(!(backend == "pcl" && density == "octree"), node, "density",
                    "support with backend pcl (pcl::Poisson returns no octree densities)", density);
            require(max_distance >= 0.0, node, "max_distance", ">= 0", max_distance);
            require(solver_divide >= 1, node, "solver_divide", ">= 1", solver_divide);
            require(iso_divide >= 1, node, "iso_divide", ">= 1", iso_divide);
        }
    };
    explicit PoissonMesher(const Config& config) : config_(config) {}

    bool needsNormals() const override { return true; }
    std::vector<std::string> providedAttributes() const override { return {"density"}; }
    // Points without a valid (non-zero) normal are ignored. Fewer than 10 usable points give
    // an empty mesh.
    TriangleMesh reconstruct(const PointCloud& points) const override;
    // Frees `points` before the solve.
    TriangleMesh reconstruct(PointCloud&& points) const override;

    const Config& config() const { return config_; }

private:
    // The rest, from the usable points (unit normals, shifted by -centre).
    TriangleMesh reconstructUsable(PointCloud&& usable, const Eigen::Vector3d& centre) const;

    Config config_;
};

}  // namespace lidarmesh
