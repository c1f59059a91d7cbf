#pragma once
// association: {type: point_map} - the nearest point of a point map (frame-to-frame and
// frame-to-map ICP), by an exact kd-tree search over the target's points, rebuilt only when
// the target changes. On a voxel-hash target (map: points) it builds the kd-tree over the
// hash's points, as exact as before and as slow: association voxel_hash searches the hash
// itself. The target normals are those of the map's points, which exist when the pipeline
// computes scan normals (the pipeline checks that case before running).

#include <memory>

#include "association/association.hpp"
#include "association/gate_config.hpp"
#include "core/kdtree.hpp"

namespace lidarmesh {

class PointMapAssociation : public Association {
public:
    using Config = GateConfig;
    explicit PointMapAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override {
        return {TargetKind::Points, TargetKind::Voxels};
    }
    bool providesNormals() const override { return false; }
    void setMaxDistance(double metres) override { config_.max_distance = metres; }
    double maxDistance() const override { return config_.max_distance; }
    void setTarget(const RegistrationTarget& target) override;
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const PointCloud> cloud_;
    // The target's cloud or voxel hash the tree was built from, held weakly and compared by
    // owner, not address: a map made after this one was freed may sit at its address with
    // the same version (a map rebuilt after a loop closure), and must not reuse its tree.
    std::weak_ptr<const void> source_;
    std::uint64_t version_ = 0;
    std::unique_ptr<KdTree3d> tree_;
};

}  // namespace lidarmesh
