#pragma once
// Map accuracy against a ground-truth point cloud, with the protocol of SHINE-Mapping and
// PIN-SLAM (derived from Atlas, Murez et al. 2020):
// - a mesh is sampled area-uniformly (Open3D's sample_points_uniformly); point and surfel maps
//   are used as they are;
// - both clouds are voxel-downsampled at `resolution` to one point per voxel, the MEAN of the
//   voxel's points, on Open3D's grid (voxel_down_sample: origin at the cloud's minimum corner
//   minus half a voxel), so dense and sparse regions weigh alike;
// - d_acc: distance of each reconstruction point to its nearest ground-truth point;
//   d_com: distance of each ground-truth point to its nearest reconstruction point;
// - truncation as in SHINE-Mapping's eval_utils.py: reconstruction points with
//   d_acc >= truncation_accuracy are dropped, ground-truth distances d_com >=
//   truncation_completeness are set to truncation_completeness;
// - accuracy = mean of the kept d_acc, completeness = mean of the clamped d_com,
//   Chamfer-L1 = (accuracy + completeness) / 2, Chamfer-L2 = sqrt((mean d_acc^2 + mean d_com^2)
//   / 2), precision = % of the kept d_acc < threshold, recall = % of the clamped d_com <
//   threshold, F-score = 2PR / (P + R) (0 when P + R = 0). If no reconstruction point is kept,
//   accuracy and the Chamfer distances are NaN and precision is 0;
// - the PUMA paper's figure: % of ground-truth points with d_com > far_distance (unclamped).
// Not done here: SHINE's optional crop of the mesh to the ground truth's bounding box.
// Nearest neighbours: the kd-tree of core/kdtree.hpp, queries in parallel (TBB).
// A mesh also gets the doubled-surface figure of eval/doubled_surface.hpp (ghost walls and
// roads; no ground truth needed), with the ghost_* settings below.

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/config.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

struct MapMetricsConfig : lidarmesh::Config<MapMetricsConfig> {  // Mai City defaults
    double resolution = 0.01;              // voxel downsampling of both clouds [m], 0 = none
    double threshold = 0.1;                // precision / recall / F-score [m]
    double truncation_accuracy = 0.2;      // accuracy drops distances >= this [m]
    double truncation_completeness = 2.0;  // completeness clamps distances at this [m]
    double far_distance = 0.03;            // PUMA's figure: % of GT points farther than this
    int mesh_samples = 10000000;           // uniform samples on a mesh
    int seed = 0;
    // Doubled surfaces (eval/doubled_surface.hpp).
    double ghost_min = 0.1;       // nearest second surface that counts [m]
    double ghost_max = 0.5;       // farthest [m]
    double ghost_angle = 25.0;    // largest angle between the two normals [deg]
    double ghost_patch = 0.1;     // the second surface must cover a disc of this radius [m]
    double ghost_density = 20.0;  // samples per m^2 of mesh, 0 = no doubled-surface figure

    template <class V>
    void fields(V& v) {
        v("resolution", resolution, "voxel downsampling of both clouds [m], 0 = none");
        v("threshold", threshold, "distance below which a point counts for precision/recall [m]");
        v("truncation_accuracy", truncation_accuracy,
          "accuracy ignores reconstruction points at least this far from the ground truth [m]");
        v("truncation_completeness", truncation_completeness,
          "completeness clamps ground-truth distances at this [m]");
        v("far_distance", far_distance,
          "report the % of ground-truth points farther than this [m]");
        v("mesh_samples", mesh_samples, "area-uniform samples drawn on a mesh");
        v("seed", seed, "random seed of the mesh sampling");
        v("ghost_min", ghost_min, "doubled surface: nearest second surface that counts [m]");
        v("ghost_max", ghost_max, "doubled surface: farthest second surface that counts [m]");
        v("ghost_angle", ghost_angle,
          "doubled surface: largest angle between the normals of the two surfaces [deg]");
        v("ghost_patch", ghost_patch,
          "doubled surface: the second surface must cover a disc of this radius [m], 0 = a "
          "point");
        v("ghost_density", ghost_density,
          "doubled surface: samples per m^2 of mesh, 0 = not computed");
    }
    void validate(const ConfigNode& node) const;
};

struct MapMetrics {
    double accuracy = 0, completeness = 0, chamfer_l1 = 0, chamfer_l2 = 0;  // metres
    double precision = 0, recall = 0, fscore = 0;                           // percent
    double far_fraction = 0;  // percent of GT points > far_distance
    std::size_t reconstruction_points = 0, ground_truth_points = 0;  // after downsampling
    // Of a mesh with ghost_density > 0 (eval/doubled_surface.hpp), else NaN and 0.
    double doubled_surface = std::numeric_limits<double>::quiet_NaN();  // percent of area
    double doubled_area = 0.0, mesh_area = 0.0;                         // m^2
};

// Area-uniform samples on the triangles (deterministic for a seed): a triangle is drawn with
// probability proportional to its area, a point in it with uniform barycentrics.
// Degenerate (zero-area) triangles are never drawn; an empty or zero-area mesh gives no points.
// With `triangle_of_sample`, it receives the index of the triangle each sample lies on.
std::vector<Eigen::Vector3d> sampleMeshUniformly(
    const TriangleMesh& mesh, std::size_t count, unsigned seed,
    std::vector<std::size_t>* triangle_of_sample = nullptr);

// One point per voxel of size `voxel` (the mean of its points) on Open3D's grid; voxel <= 0
// returns the points unchanged. The output is in Morton order of the voxels.
std::vector<Eigen::Vector3d> voxelMeanDownsample(const std::vector<Eigen::Vector3d>& points,
                                                 double voxel);

// Throws DataError if either cloud is empty (after downsampling it cannot become empty).
MapMetrics evaluateMap(const std::vector<Eigen::Vector3d>& reconstruction,
                       const std::vector<Eigen::Vector3d>& ground_truth,
                       const MapMetricsConfig& config);
// evaluateMap on config.mesh_samples area-uniform samples of the mesh (DataError for a mesh
// without area), and the mesh's doubled surface (evaluateDoubledSurface).
MapMetrics evaluateMesh(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& ground_truth,
                        const MapMetricsConfig& config);

}  // namespace lidarmesh
