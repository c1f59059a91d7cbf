#pragma once
// Stage `pruner`: removes unreliable parts of a reconstructed mesh. PUMA drops the vertices of
// lowest Poisson density, which lie far from the input points (Vizzo et al. 2021, Sec. III-C).

#include <string>
#include <vector>

#include "core/registry.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

class Pruner {
public:
    virtual ~Pruner() = default;
    // Vertex attributes the pruner reads; the mesher must provide them (checked at build).
    virtual std::vector<std::string> requiredAttributes() const = 0;
    virtual void prune(TriangleMesh& mesh) const = 0;
};

Registry<Pruner>& prunerRegistry();

}  // namespace lidarmesh
