#pragma once
// Stage `association`: pairs each source point with a point of the map's registration target.
// PUMA (Vizzo et al. 2021, Sec. III-B) casts a ray per point onto the mesh; the alternatives of
// its Table II/III search the nearest mesh vertex or a point sampled on the triangles.

#include <vector>

#include "association/correspondences.hpp"
#include "core/registration_target.hpp"
#include "core/registry.hpp"

namespace lidarmesh {

class Association {
public:
    virtual ~Association() = default;
    // Target kinds this association can search (checked against the map before any data).
    virtual std::vector<TargetKind> accepts() const = 0;
    // True when every correspondence carries a target normal. Point-map search has normals
    // only when the map's points have them.
    virtual bool providesNormals() const = 0;
    // True when each target lies on the source point's own sensor ray (ray casting): the
    // difference p - q then measures range only, so a metric must use the target normal.
    virtual bool pairsAlongRays() const { return false; }
    // The outlier gate from now on [m]: pairs farther apart are dropped (an adaptive gate,
    // registration/adaptive_gate.hpp, sets it before every scan).
    virtual void setMaxDistance(double metres) = 0;
    virtual double maxDistance() const = 0;
    // Use `target` from now on; rebuilds the search structure only if its version changed.
    virtual void setTarget(const RegistrationTarget& target) = 0;
    // Pairs for `points` (world frame, under the current pose estimate) seen from `origin`
    // (the sensor centre in the world frame). Pairs farther apart than the gate are dropped.
    virtual void associate(const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& origin, Correspondences& out) const = 0;
};

Registry<Association>& associationRegistry();

}  // namespace lidarmesh
