// The built-in mesh pruners: one line each.
#include "pruning/density_pruners.hpp"
#include "pruning/no_pruner.hpp"

namespace lidarmesh {

Registry<Pruner>& prunerRegistry() {
    static Registry<Pruner> registry = [] {
        Registry<Pruner> r("pruner");
        r.add<NoPruner>("none", "keep every vertex");
        r.add<DensityQuantilePruner>("density_quantile", "drop the lowest density quantile (PUMA)");
        r.add<MinDensityPruner>("min_density", "drop vertices below a density");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
