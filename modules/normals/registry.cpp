// The built-in normal estimators: one line each.
#include "normals/no_normals.hpp"
#include "normals/pca_normals.hpp"
#include "normals/range_image_normals.hpp"

namespace lidarmesh {

Registry<NormalEstimator>& normalsRegistry() {
    static Registry<NormalEstimator> registry = [] {
        Registry<NormalEstimator> r("normals");
        r.add<NoNormals>("none", "no normals (point-to-point ICP)");
        r.add<RangeImageNormals>("range_image", "cross product on a spherical range image (PUMA)");
        r.add<PcaNormals>("pca", "PCA of the k nearest neighbours");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
