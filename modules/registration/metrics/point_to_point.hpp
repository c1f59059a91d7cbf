#pragma once
// metric: {type: point_to_point} - r = p - q (Besl and McKay 1992).

#include "registration/metric.hpp"

namespace lidarmesh {

class PointToPoint : public Metric {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit PointToPoint(const Config&) {}
    bool needsTargetNormals() const override { return false; }
    LinearSystem linearize(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Correspondences& pairs, const Kernel& kernel) const override;
};

}  // namespace lidarmesh
