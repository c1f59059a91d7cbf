#pragma once
// association: {type: voxel_hash} - the nearest point of the map's voxel hash (map: points),
// searched where the map keeps it: the query's voxel and its 26 neighbours, as KISS-ICP does
// (Vizzo et al., RA-L 2023, Sec. III-D), with no index to rebuild when the map changes. Exact
// whenever the nearest map point lies within one map voxel; farther pairs are the nearest
// within those 27 voxels (or dropped by the gate). Parallel over the points (TBB).

#include <memory>

#include "association/association.hpp"
#include "association/gate_config.hpp"

namespace lidarmesh {

class VoxelHashAssociation : public Association {
public:
    using Config = GateConfig;
    explicit VoxelHashAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override { return {TargetKind::Voxels}; }
    bool providesNormals() const override { return false; }
    void setMaxDistance(double metres) override { config_.max_distance = metres; }
    double maxDistance() const override { return config_.max_distance; }
    void setTarget(const RegistrationTarget& target) override { voxels_ = target.voxels; }
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const VoxelHashMap> voxels_;
};

}  // namespace lidarmesh
