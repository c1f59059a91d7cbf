#pragma once
// The truncated signed distance volume behind map: {type: tsdf}, on one OpenVDB grid whose
// samples hold a signed distance and a weight in 32 bits (tsdf_sample.hpp), in the manner of
// VDBFusion (Vizzo et al., "VDBFusion: Flexible and Efficient TSDF Integration of Range
// Sensor Data", Sensors 2022). OpenVDB stays inside tsdf_volume.cpp: its headers are heavy,
// and nothing else needs them.
//
// A sample (i, j, k) sits at world (i, j, k) * voxel_size. Unobserved samples hold the
// background: distance +truncation, weight 0.

#include <cstddef>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/triangle_mesh.hpp"
#include "maps/detail/block_key.hpp"

namespace lidarmesh::maps_detail {

struct TsdfParams {
    double voxel_size = 0.1;        // metres
    double truncation = 0.3;        // metres
    bool linear_weighting = false;  // false: every sample of a ray weighs 1
    bool space_carving = false;     // true: update the free space from the sensor on
    // With point normals: the distance of a sample is its projective distance times the
    // incidence cosine |n . ray| (the distance to the point's tangent plane), and the ray is
    // followed to +-truncation of that distance, i.e. truncation / cosine along the ray, the
    // cosine clamped at min_cosine. On surfaces seen at a grazing angle (the road beyond a
    // few metres) the projective band of +-truncation is a few centimetres thick across the
    // surface and misses the sample layers on one side, so those cells are never meshed.
    double min_cosine = 1.0;  // 1: projective distance only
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
    // As above (the same result, on all cores), and records in `changed` every block (OpenVDB
    // leaf of kBlockSize^3 samples) whose meshing reads an updated sample: the largest change
    // of a distance that can move the surface - of a sample within a cell diagonal of the zero
    // level (before or after) or changing sign, 0 if none - and the signs of the samples within
    // that band seen for the first time (bit 0: negative, 1: positive). Block b meshes the
    // cells whose lowest sample is in it, reading its samples and `margin` more on each side
    // (readBlock), so a sample near b's faces also changes its neighbours there. `normals`
    // (world frame, one per point, zero = none) is used when min_cosine < 1.
    struct BlockChange {
        float change = 0.0F;     // metres
        std::uint8_t fresh = 0;  // signs of first-seen samples near the surface
    };
    using BlockChanges = std::unordered_map<BlockKey, BlockChange>;
    void integrate(const std::vector<Eigen::Vector3d>& points,
                   const std::vector<Eigen::Vector3d>& normals, const Eigen::Vector3d& origin,
                   int margin, BlockChanges& changed);

    // The (kBlockSamples + 2 margin)^3 samples around block `block`'s cells - its own, one
    // layer of its +x, +y, +z neighbours and `margin` more each way - from the lowest, x
    // slowest: distance [m] and weight.
    static constexpr int kBlockSamples = kBlockSize + 1;
    void readBlock(const Eigen::Vector3i& block, int margin, float* distance, float* weight) const;
    // Every block with samples (only those can have an observed cell), in key order.
    std::vector<BlockKey> blockKeys() const;

    // Marching cubes of the zero level (OpenVDB's volumeToMesh), keeping only the surface in
    // cells whose 8 samples all have weight >= min_weight: the others border unobserved space,
    // where the background (+truncation) meets observed negative distances behind a surface
    // and would add a false sheet one truncation behind every wall. With `region`, only the
    // samples inside it are meshed. Triangle and vertex normals point to free space; the
    // vertex attribute "weight" is the smallest weight of the vertex's cell.
    TriangleMesh extractMesh(double min_weight,
                             const std::optional<Eigen::AlignedBox3d>& region = std::nullopt) const;

    // Removes these blocks' samples altogether (a map forgetting what the sensor left far
    // behind); keys without samples are ignored.
    void removeBlocks(const std::vector<BlockKey>& keys);

    // Removes the samples whose weight is below min_weight (VDBFusion's Prune).
    void prune(double min_weight);

    // Trilinear signed distance at p; nullopt if a sample of its cell has weight < min_weight.
    std::optional<double> signedDistance(const Eigen::Vector3d& p, double min_weight) const;

    std::size_t activeVoxels() const;
    // The grid's own memory use (openvdb::Grid::memUsage()): distances and weights.
    std::size_t gridBytes() const;

private:
    struct Grids;
    TsdfParams params_;
    std::unique_ptr<Grids> grids_;
};

}  // namespace lidarmesh::maps_detail
