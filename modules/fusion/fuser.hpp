#pragma once
// Stage `fuser`: merges a finished local mesh window into the global mesh (PUMA adds one every
// M = 30 scans and removes duplicates, Vizzo et al. 2021, Sec. III-C).

#include "core/registry.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

class Fuser {
public:
    virtual ~Fuser() = default;
    // Scans between two fusions (M); 0 = never.
    virtual int every() const = 0;
    virtual void fuse(TriangleMesh& global, const TriangleMesh& window) const = 0;
    // How far beyond the window's bounding box fuse() may change the global mesh [m]: a map
    // that hands it only the part of the global mesh near the window hands it at least this.
    virtual double reach() const { return 0.0; }
};

// The built-in fusers (mesh_window, none).
Registry<Fuser>& fuserRegistry();

}  // namespace lidarmesh
