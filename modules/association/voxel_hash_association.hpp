#pragma once
// association: {type: voxel_hash} - the nearest point of the map's voxel hash (map: points),
// searched where the map keeps it: the query's voxel and its 26 neighbours, as KISS-ICP does
// (Vizzo et al., RA-L 2023, Sec. III-D), with no index to rebuild when the map changes. Exact
// whenever the nearest map point lies within one map voxel; farther pairs are the nearest
// within those 27 voxels (or dropped by the gate). Parallel over the points (TBB).

#include <memory>

#include "association/association.hpp"

namespace lidarmesh {

class VoxelHashAssociation : public Association {
public:
    struct Config : lidarmesh::Config<Config> {
        double max_distance = 1.0;  // sigma_d, metres
        template <class V>
        void fields(V& v) {
            v("max_distance", max_distance, "outlier gate: pairs farther apart are dropped [m]");
        }
        void validate(const ConfigNode& node) const {
            require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
        }
    };
    explicit VoxelHashAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override { return {TargetKind::Voxels}; }
    bool providesNormals() const override { return false; }
    void setTarget(const RegistrationTarget& target) override { voxels_ = target.voxels; }
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const VoxelHashMap> voxels_;
};

}  // namespace lidarmesh
