#include "pruning/density_pruners.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lidarmesh {

namespace {
const std::vector<double>& densities(const TriangleMesh& mesh, const std::string& attribute) {
    const auto it = mesh.vertex_attributes.find(attribute);
    if (it == mesh.vertex_attributes.end() || it->second.size() != mesh.vertices.size()) {
        throw DataError("pruner: the mesh has no per-vertex '" + attribute + "' attribute");
    }
    return it->second;
}

void keepAtLeast(TriangleMesh& mesh, const std::vector<double>& d, double threshold) {
    std::vector<bool> keep(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) keep[i] = d[i] >= threshold;
    mesh.keepVertices(keep);
}
}  // namespace

void DensityQuantilePruner::prune(TriangleMesh& mesh) const {
    if (mesh.vertices.empty() || config_.quantile <= 0.0) return;
    const std::vector<double>& d = densities(mesh, config_.attribute);
    std::vector<double> sorted = d;
    const auto k = static_cast<std::size_t>(std::floor(config_.quantile * (sorted.size() - 1)));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    // Strictly below the quantile goes, as "densities < quantile" in the reference code.
    keepAtLeast(mesh, d, sorted[k]);
}

void MinDensityPruner::prune(TriangleMesh& mesh) const {
    if (mesh.vertices.empty()) return;
    keepAtLeast(mesh, densities(mesh, config_.attribute), config_.min_density);
}

}  // namespace lidarmesh
