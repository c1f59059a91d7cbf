// The built-in global-map fusers: one line each.
#include "fusion/fuser.hpp"

namespace lidarmesh {

Registry<Fuser>& fuserRegistry() {
    static Registry<Fuser> registry("fuser");
    return registry;
}

}  // namespace lidarmesh
