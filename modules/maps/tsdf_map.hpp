#pragma once
// map: {type: tsdf} - a truncated signed distance field on OpenVDB, as VDBFusion builds it
// (Vizzo et al., Sensors 2022): the TSDF baseline of PUMA's Table I and Fig. 4 (0.10 m voxels).
//
//   map:
//     type: tsdf
//     voxel_size: 0.1        # metres
//     truncation: 3.0        # voxels (0.3 m)
//     weighting: constant    # constant | linear (drop-off behind the surface)
//     space_carving: false   # true: also update the free space from the sensor to the point
//     min_weight: 0.5        # a cell is meshed when its 8 samples all weigh at least this
//     prune_every: 0         # scans between removals of samples lighter than min_weight
//     remesh_every: 1        # k: re-extract the registration target every k scans
//     target_range: 0.0      # half-width [m] of the cube around the sensor meshed for the
//                            # target, 0 = all
//
// Registration target: a Mesh - the zero level extracted by marching cubes after the first
// scan and then every `remesh_every` scans, with triangle normals - so PUMA's own association
// (ray_cast), and nearest_neighbor / mesh_sample, run on a TSDF exactly as on the Poisson mesh:
// the comparison changes only the map. (A point target would make it an ICP on resampled
// points instead.) mesh() extracts the whole field again; memoryBytes() is the two grids' own
// memory use (distance and weight, openvdb::Grid::memUsage), not the derived target mesh.

#include <memory>

#include "maps/map.hpp"

namespace lidarmesh {

namespace maps_detail {
class TsdfVolume;
}

class TsdfMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        double voxel_size = 0.1;
        double truncation = 3.0;  // voxels
        std::string weighting = "constant";
        bool space_carving = false;
        double min_weight = 0.5;
        int prune_every = 0;
        int remesh_every = 1;
        double target_range = 0.0;
        template <class V>
        void fields(V& v) {
            v("voxel_size", voxel_size, "voxel edge [m]");
            v("truncation", truncation, "truncation distance [voxels]");
            v("weighting", weighting, Choices{"constant", "linear"},
              "sample weight: constant, or linear drop-off behind the surface");
            v("space_carving", space_carving, "update the free space from the sensor on");
            v("min_weight", min_weight, "cells with a lighter sample are not meshed");
            v("prune_every", prune_every, "scans between removals of light samples, 0 = never");
            v("remesh_every", remesh_every, "re-extract the target mesh every k scans");
            v("target_range", target_range,
              "target: mesh the cube of this half-width around the sensor [m], 0 = all");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit TsdfMap(const Config& config);
    ~TsdfMap() override;

    std::vector<TargetKind> provides() const override { return {TargetKind::Mesh}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override {
        return RegistrationTarget::ofMesh(target_, version_);
    }
    std::size_t memoryBytes() const override;
    // tsdf_grid (distances and weights).
    std::vector<std::pair<std::string, std::size_t>> memoryParts() const override;
    // The zero level of the whole field.
    std::optional<TriangleMesh> mesh() const override;

    // Trilinear signed distance [m] at a world point; nullopt where it is not observed well
    // enough (a sample of its cell weighs less than min_weight).
    std::optional<double> signedDistance(const Eigen::Vector3d& p) const;
    std::size_t activeVoxels() const;

private:
    Config config_;
    std::unique_ptr<maps_detail::TsdfVolume> volume_;
    std::shared_ptr<const TriangleMesh> target_;
    std::uint64_t version_ = 0;
    int scans_ = 0;
};

}  // namespace lidarmesh
