#pragma once
// The sub-stages a mesh map is built from, as StageSpec slots: the registry each is read
// through and the type used when its section is absent (PUMA's choices).

#include "fusion/fuser.hpp"
#include "maps/stage_spec.hpp"
#include "meshing/mesher.hpp"
#include "pruning/pruner.hpp"

namespace lidarmesh {

struct MesherSlot {
    using Interface = Mesher;
    static Registry<Mesher>& registry() { return mesherRegistry(); }
    static constexpr const char* default_type = "poisson";
};

struct PrunerSlot {
    using Interface = Pruner;
    static Registry<Pruner>& registry() { return prunerRegistry(); }
    static constexpr const char* default_type = "density_quantile";
};

struct FuserSlot {
    using Interface = Fuser;
    static Registry<Fuser>& registry() { return fuserRegistry(); }
    static constexpr const char* default_type = "mesh_window";
};

}  // namespace lidarmesh
