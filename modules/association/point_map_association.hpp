#pragma once
// association: {type: point_map} - nearest neighbour among the map's points, searched in a
// voxel hash whose cell equals the gate, so the 27 cells around a point hold every candidate
// (the search of KISS-ICP, Vizzo et al. 2023). For frame-to-frame and frame-to-map ICP.

#include <unordered_map>

#include "association/association.hpp"
#include "association/voxel_hash.hpp"

namespace lidarmesh {

class PointMapAssociation : public Association {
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
    explicit PointMapAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override { return {TargetKind::Points}; }
    // The normals are those of the map's points, which exist only when the pipeline computes
    // scan normals; the pipeline checks that case.
    bool providesNormals() const override { return false; }
    void setTarget(const RegistrationTarget& target) override;
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;

private:
    Config config_;
    std::shared_ptr<const PointCloud> cloud_;
    std::uint64_t version_ = 0;
    std::unordered_map<Voxel, std::vector<int>, VoxelHash> grid_;
};

}  // namespace lidarmesh
