#pragma once
// association: {type: ray_cast} - PUMA's data association (Vizzo et al. 2021, Sec. III-B): a
// ray from the sensor origin through each scan point; its first hit on the mesh is the target
// point q, the hit triangle's normal the target normal. Pairs with ||p - q|| > sigma_d are
// outliers. Embree 3 ray streams on all cores. A map that keeps its own committed scene
// (TargetKind::RayScene, map: tsdf_blocks) is cast against as it is; a flat mesh gets a BVH
// built here whenever its version changes.

#include <memory>

#include "association/association.hpp"
#include "raycast/embree_scene.hpp"

namespace lidarmesh {

class RayCastAssociation : public Association {
public:
    struct Config : lidarmesh::Config<Config> {
        double max_distance = 1.0;  // sigma_d, metres
        // Rays are cast up to the point's range times this factor, so a point slightly in
        // front of the surface still finds it.
        double range_margin = 1.5;
        template <class V>
        void fields(V& v) {
            v("max_distance", max_distance, "outlier gate sigma_d [m]");
            v("range_margin", range_margin, "rays end at range x this factor");
        }
        void validate(const ConfigNode& node) const {
            require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
            require(range_margin >= 1.0, node, "range_margin", ">= 1", range_margin);
        }
    };
    explicit RayCastAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override {
        return {TargetKind::Mesh, TargetKind::RayScene};
    }
    bool providesNormals() const override { return true; }
    void setMaxDistance(double metres) override { config_.max_distance = metres; }
    double maxDistance() const override { return config_.max_distance; }
    bool pairsAlongRays() const override { return true; }
    void setTarget(const RegistrationTarget& target) override;
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const TriangleMesh> mesh_;
    std::uint64_t version_ = 0;
    std::shared_ptr<const RayCaster> scene_;
};

}  // namespace lidarmesh
