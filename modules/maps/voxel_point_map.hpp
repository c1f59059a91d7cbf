#pragma once
// map: {type: points} - a raw point map: at most `max_points_per_voxel` points per voxel, in a
// voxel hash updated in place (the map of KISS-ICP, Vizzo et al. 2023), optionally cropped to
// `max_range` around the sensor. With max_range: 0 it keeps everything: the "points" baseline
// of PUMA's Fig. 4 memory comparison; with a crop it is the target of frame-to-map ICP.
//
// Target: the voxel hash itself (voxel_hash association, or point_map, which builds a kd-tree
// over its points).

#include <memory>

#include "core/voxel_hash_map.hpp"
#include "maps/map.hpp"

namespace lidarmesh {

class VoxelPointMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        double voxel_size = 0.5;  // metres
        int max_points_per_voxel = 20;
        double max_range = 100.0;  // metres around the sensor, 0 = keep all
        template <class V>
        void fields(V& v) {
            v("voxel_size", voxel_size, "voxel edge [m]");
            v("max_points_per_voxel", max_points_per_voxel, "points kept per voxel");
            v("max_range", max_range, "drop voxels farther from the sensor [m], 0 keeps all");
        }
        void validate(const ConfigNode& node) const {
            require(voxel_size > 0.0, node, "voxel_size", "> 0", voxel_size);
            require(max_points_per_voxel >= 1 &&
                        max_points_per_voxel <= VoxelHashMap::kMaxPointsPerVoxel,
                    node, "max_points_per_voxel", "in [1, 1000]", max_points_per_voxel);
            require(max_range >= 0.0, node, "max_range", ">= 0", max_range);
        }
    };
    explicit VoxelPointMap(const Config& config)
        : config_(config),
          voxels_(std::make_shared<VoxelHashMap>(config.voxel_size, config.max_points_per_voxel)) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Voxels}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override {
        return RegistrationTarget::ofVoxels(voxels_, version_);
    }
    std::size_t memoryBytes() const override { return voxels_->memoryBytes(); }
    std::optional<PointCloud> cloud() const override { return voxels_->toCloud(); }
    bool checkpointable() const override { return true; }
    void save(CheckpointWriter& out) const override;
    void load(CheckpointReader& in) override;

private:
    Config config_;
    std::shared_ptr<VoxelHashMap> voxels_;
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
