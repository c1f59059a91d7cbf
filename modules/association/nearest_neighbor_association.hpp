#pragma once
// association: {type: nearest_neighbor} - the nearest mesh vertex, with its vertex normal:
// the "NN" data association of PUMA's Table II (kd-tree over the vertices).

#include <memory>

#include "association/association.hpp"
#include "association/gate_config.hpp"
#include "core/kdtree.hpp"

namespace lidarmesh {

class NearestNeighborAssociation : public Association {
public:
    using Config = GateConfig;
    explicit NearestNeighborAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override { return {TargetKind::Mesh}; }
    bool providesNormals() const override { return true; }
    void setMaxDistance(double metres) override { config_.max_distance = metres; }
    double maxDistance() const override { return config_.max_distance; }
    void setTarget(const RegistrationTarget& target) override;
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const TriangleMesh> mesh_;
    std::vector<Eigen::Vector3d> normals_;  // vertex normals of mesh_
    std::uint64_t version_ = 0;
    std::unique_ptr<KdTree3d> tree_;
};

}  // namespace lidarmesh
