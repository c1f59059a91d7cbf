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
    // compute(), returning the points to register when they are not the scan it filled: only
    // range_image with vertex_map: registration returns them (the scan's vertex map, made from
    // the same projection, while the map receives every point). nullopt: register the scan.
    virtual std::optional<Scan> computeWithSource(Scan& scan) const {
        compute(scan);
        return std::nullopt;
    }
};

// Every built-in normal estimator; see registry.cpp.
Registry<NormalEstimator>& normalsRegistry();

}  // namespace lidarmesh
