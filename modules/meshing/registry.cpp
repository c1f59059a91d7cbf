// The built-in meshers: one line each. (PPM, being incremental, is a map: map: {type: ppm}.)
#include "meshing/poisson_mesher.hpp"

namespace lidarmesh {

Registry<Mesher>& mesherRegistry() {
    static Registry<Mesher> registry = [] {
        Registry<Mesher> r("mesher");
        r.add<PoissonMesher>("poisson", "screened Poisson reconstruction with densities (PUMA)");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
