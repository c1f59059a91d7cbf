#pragma once
// normals: {type: pca} - the normal of each point is the eigenvector of the smallest eigenvalue
// of the covariance of its k nearest neighbours (within `radius`), oriented to the sensor.

#include "normals/normal_estimator.hpp"

namespace lidarmesh {

class PcaNormals : public NormalEstimator {
public:
    struct Config : lidarmesh::Config<Config> {
        int k = 20;
        double radius = 0.5;  // metres; neighbours beyond are ignored (0 = no limit)
        int min_neighbors = 5;
        template <class V>
        void fields(V& v) {
            v("k", k, "number of nearest neighbours");
            v("radius", radius, "largest neighbour distance [m], 0 for none");
            v("min_neighbors", min_neighbors, "fewer neighbours within radius: no normal");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit PcaNormals(const Config& config) : config_(config) {}
    void compute(Scan& scan) const override;

private:
    Config config_;
};

}  // namespace lidarmesh
