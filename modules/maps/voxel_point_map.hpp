#pragma once
// map: {type: points} - a raw point map: at most `max_points_per_voxel` points per voxel, in a
// voxel hash (the map of KISS-ICP, Vizzo et al. 2023), optionally cropped to `max_range`
// around the sensor. With max_range: 0 it keeps everything: the "points" baseline of PUMA's
// Fig. 4 memory comparison; with a crop it is the target of frame-to-map ICP.

#include <unordered_map>

#include "core/voxel_hash.hpp"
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
            require(max_points_per_voxel >= 1, node, "max_points_per_voxel", ">= 1",
                    max_points_per_voxel);
            require(max_range >= 0.0, node, "max_range", ">= 0", max_range);
        }
    };
    explicit VoxelPointMap(const Config& config) : config_(config) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Points}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override { return {nullptr, cloud_, version_}; }
    std::size_t memoryBytes() const override;
    std::optional<PointCloud> cloud() const override { return *cloud_; }

private:
    struct Cell {
        std::vector<Eigen::Vector3d> points;
        std::vector<Eigen::Vector3d> normals;
    };
    Config config_;
    std::unordered_map<Voxel, Cell, VoxelHash> voxels_;
    std::shared_ptr<PointCloud> cloud_ = std::make_shared<PointCloud>();
    std::uint64_t version_ = 0;
    bool with_normals_ = false;
};

}  // namespace lidarmesh
