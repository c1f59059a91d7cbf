// The built-in global-map fusers: one line each.
#include "fusion/mesh_window_fuser.hpp"
#include "fusion/no_fuser.hpp"

namespace lidarmesh {

Registry<Fuser>& fuserRegistry() {
    static Registry<Fuser> registry = [] {
        Registry<Fuser> r("fuser");
        r.add<MeshWindowFuser>("mesh_window",
                               "local meshes into the global mesh, overlaps merged, not stacked");
        r.add<NoFuser>("none", "no global mesh (odometry only)");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
