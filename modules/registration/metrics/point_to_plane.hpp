#pragma once
// metric: {type: point_to_plane} - r = n . (p - q), the distance to the target's tangent plane
// (Chen and Medioni 1992); PUMA's best metric (Vizzo et al. 2021, Eq. 2).

#include "registration/metric.hpp"

namespace lidarmesh {

class PointToPlane : public Metric {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit PointToPlane(const Config&) {}
    bool needsTargetNormals() const override { return true; }
    LinearSystem linearize(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Correspondences& pairs, const Kernel& kernel) const override;
};

}  // namespace lidarmesh
