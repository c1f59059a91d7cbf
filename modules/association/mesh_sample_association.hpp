#pragma once
// association: {type: mesh_sample} - nearest of points sampled uniformly on the triangles,
// with the sampled triangle's normal: the alternative to ray casting in PUMA's Table III.

#include <memory>

#include "association/association.hpp"
#include "core/kdtree.hpp"

namespace lidarmesh {

class MeshSampleAssociation : public Association {
public:
    struct Config : lidarmesh::Config<Config> {
        double max_distance = 1.0;      // sigma_d, metres
        double samples_per_m2 = 100.0;  // sampling density on the surface
        int seed = 0;
        template <class V>
        void fields(V& v) {
            v("max_distance", max_distance, "outlier gate sigma_d [m]");
            v("samples_per_m2", samples_per_m2, "points sampled per square metre of mesh");
            v("seed", seed, "random seed of the sampling");
        }
        void validate(const ConfigNode& node) const {
            require(max_distance > 0.0, node, "max_distance", "> 0", max_distance);
            require(samples_per_m2 > 0.0, node, "samples_per_m2", "> 0", samples_per_m2);
        }
    };
    explicit MeshSampleAssociation(const Config& config) : config_(config) {}

    std::vector<TargetKind> accepts() const override { return {TargetKind::Mesh}; }
    bool providesNormals() const override { return true; }
    void setMaxDistance(double metres) override { config_.max_distance = metres; }
    double maxDistance() const override { return config_.max_distance; }
    void setTarget(const RegistrationTarget& target) override;
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                   Correspondences& out) const override;
    std::size_t numSamples() const { return samples_.size(); }

private:
    Config config_;
    std::shared_ptr<const TriangleMesh> mesh_;
    std::uint64_t version_ = 0;
    std::vector<Eigen::Vector3d> samples_;
    std::vector<Eigen::Vector3d> sample_normals_;
    std::unique_ptr<KdTree3d> tree_;
};

}  // namespace lidarmesh
