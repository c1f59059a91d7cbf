#pragma once
// pruner: {type: density_quantile} drops the vertices whose density is in the lowest `quantile`
// (PUMA: 0.1), with their triangles; {type: min_density} drops those below a fixed value.

#include "pruning/pruner.hpp"

namespace lidarmesh {

class DensityQuantilePruner : public Pruner {
public:
    struct Config : lidarmesh::Config<Config> {
        double quantile = 0.1;
        std::string attribute = "density";
        template <class V>
        void fields(V& v) {
            v("quantile", quantile, "fraction of lowest-density vertices to drop");
            v("attribute", attribute, "vertex attribute holding the density");
        }
        void validate(const ConfigNode& node) const {
            require(quantile >= 0.0 && quantile < 1.0, node, "quantile", "in [0, 1)", quantile);
        }
    };
    explicit DensityQuantilePruner(const Config& config) : config_(config) {}
    std::vector<std::string> requiredAttributes() const override { return {config_.attribute}; }
    void prune(TriangleMesh& mesh) const override;

private:
    Config config_;
};

class MinDensityPruner : public Pruner {
public:
    struct Config : lidarmesh::Config<Config> {
        double min_density = 0.0;
        std::string attribute = "density";
        template <class V>
        void fields(V& v) {
            v("min_density", min_density, "vertices with a lower density are dropped");
            v("attribute", attribute, "vertex attribute holding the density");
        }
    };
    explicit MinDensityPruner(const Config& config) : config_(config) {}
    std::vector<std::string> requiredAttributes() const override { return {config_.attribute}; }
    void prune(TriangleMesh& mesh) const override;

private:
    Config config_;
};

}  // namespace lidarmesh
