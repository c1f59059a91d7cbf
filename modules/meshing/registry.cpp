// The built-in meshers: one line each.
#include "meshing/mesher.hpp"

namespace lidarmesh {

Registry<Mesher>& mesherRegistry() {
    static Registry<Mesher> registry("mesher");
    return registry;
}

}  // namespace lidarmesh
