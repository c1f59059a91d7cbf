#pragma once
// Stage `mesher`: a surface reconstruction of the points of a local map (world frame, with
// normals). PUMA uses screened Poisson (Kazhdan and Hoppe 2013) with per-vertex densities.

#include <string>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/registry.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

class Mesher {
public:
    virtual ~Mesher() = default;
    // True when reconstruct() needs input normals (Poisson does).
    virtual bool needsNormals() const = 0;
    // Vertex attributes the output carries, e.g. {"density"} (checked against the pruner).
    virtual std::vector<std::string> providedAttributes() const = 0;
    virtual TriangleMesh reconstruct(const PointCloud& points) const = 0;
    // The same, from points the caller has no further use for: a mesher may free them before
    // its own peak (Poisson's octree), where the caller's copy would otherwise sit too.
    virtual TriangleMesh reconstruct(PointCloud&& points) const {
        return reconstruct(static_cast<const PointCloud&>(points));
    }
};

// The built-in meshers (poisson). PPM updates its mesh scan by scan, so it is a map stage:
// map: {type: ppm}.
Registry<Mesher>& mesherRegistry();

}  // namespace lidarmesh
