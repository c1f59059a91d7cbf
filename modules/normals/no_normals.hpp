#pragma once
// normals: {type: none} - no normals (for point-to-point ICP).

#include "normals/normal_estimator.hpp"

namespace lidarmesh {

class NoNormals : public NormalEstimator {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit NoNormals(const Config&) {}
    void compute(Scan& scan) const override { scan.normals.clear(); }
    bool producesNormals() const override { return false; }
};

}  // namespace lidarmesh
