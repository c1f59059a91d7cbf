#pragma once
// The truncated signed distance volume behind map: {type: tsdf}, on two OpenVDB float grids
// (signed distance and weight), in the manner of VDBFusion (Vizzo et al., "VDBFusion: Flexible
// and Efficient TSDF Integration of Range Sensor Data", Sensors 2022). OpenVDB stays inside
// tsdf_volume.cpp: its headers are heavy, and nothing else needs them.
//
// A sample (i, j, k) sits at world (i, j, k) * voxel_size. Unobserved samples hold the
// background: distance +truncation, weight 0.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::maps_detail {

struct TsdfParams {
    double voxel_size = 0.1;        // metres
    double truncation = 0.3;        // metres
    bool linear_weighting = false;  // false: every sample of a ray weighs 1
    bool space_carving = false;     // true: update the free space from the sensor on
};

class TsdfVolume {
public:
    explicit TsdfVolume(const TsdfParams& params);
    ~TsdfVolume();
    TsdfVolume(const TsdfVolume&) = delete;
    TsdfVolume& operator=(const TsdfVolume&) = delete;

    // Projective integration of one scan (world frame) seen from `origin`: along each ray, the
    // samples from depth - truncation (or from the origin, with space carving) to depth +
    // truncation get the distance depth - (sample - origin) . ray, clipped at +truncation, and
    // are averaged with their previous values by weight (Curless & Levoy 1996).
    void integrate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin);

    // Marching cubes of the zero level (OpenVDB's volumeToMesh), keeping only the surface in
    // cells whose 8 samples all have weight >= min_weight: the others border unobserved space,
    // where the background (+truncation) meets observed negative distances behind a surface
    // and would add a false sheet one truncation behind every wall. With `region`, only the
    // samples inside it are meshed. Triangle and vertex normals point to free space; the
    // vertex attribute "weight" is the smallest weight of the vertex's cell.
    TriangleMesh extractMesh(double min_weight,
                             const std::optional<Eigen::AlignedBox3d>& region = std::nullopt) const;

    // Removes the samples whose weight is below min_weight (VDBFusion's Prune).
    void prune(double min_weight);

    // Trilinear signed distance at p; nullopt if a sample of its cell has weight < min_weight.
    std::optional<double> signedDistance(const Eigen::Vector3d& p, double min_weight) const;

    std::size_t activeVoxels() const;
    // The grids' own memory use (openvdb::Grid::memUsage()).
    std::size_t distanceBytes() const;
    std::size_t weightBytes() const;

private:
    struct Grids;
    TsdfParams params_;
    std::unique_ptr<Grids> grids_;
};

}  // namespace lidarmesh::maps_detail
