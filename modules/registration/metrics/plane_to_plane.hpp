#pragma once
// metric: {type: plane_to_plane} - Generalized-ICP (Segal et al. 2009): the residual
// e = p - q weighted by (C_q + R C_p R^T)^-1, with each covariance built from the point's
// normal as a flat disc, C = eps n n^T + (I - n n^T) (Segal et al., Sec. III-B).

#include "registration/metric.hpp"

namespace lidarmesh {

class PlaneToPlane : public Metric {
public:
    struct Config : lidarmesh::Config<Config> {
        double epsilon = 1e-3;  // disc thickness relative to its extent
        template <class V>
        void fields(V& v) {
            v("epsilon", epsilon, "covariance along the normal, relative to the tangent plane");
        }
        void validate(const ConfigNode& node) const {
            require(epsilon > 0.0 && epsilon < 1.0, node, "epsilon", "in (0, 1)", epsilon);
        }
    };
    explicit PlaneToPlane(const Config& config) : config_(config) {}
    bool needsTargetNormals() const override { return true; }
    bool needsSourceNormals() const override { return true; }
    LinearSystem linearize(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Correspondences& pairs, const Kernel& kernel) const override;

private:
    Config config_;
};

}  // namespace lidarmesh
