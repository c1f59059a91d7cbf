#pragma once
// Stage `normals`: per-point surface normals of a scan, in the sensor frame, oriented towards
// the sensor. Points without a reliable normal get the zero vector.

#include <optional>

#include "core/registry.hpp"
#include "core/scan.hpp"

namespace lidarmesh {

class NormalEstimator {
public:
    virtual ~NormalEstimator() = default;
    // Fills scan.normals (one per point), or clears them for the `none` estimator.
    virtual void compute(Scan& scan) const = 0;
    // False for `none`: metrics that need normals refuse to run with it.
    virtual bool producesNormals() const { return true; }
    // The points to register, when they are not the scan that compute() filled: only
    // range_image with vertex_map: registration returns one (the scan's vertex map, while the
    // map receives every point). nullopt: register the scan itself.
    virtual std::optional<Scan> registrationSource(const Scan& /*scan*/) const { return std::nullopt; }
};

// Every built-in normal estimator; see registry.cpp.
Registry<NormalEstimator>& normalsRegistry();

}  // namespace lidarmesh
