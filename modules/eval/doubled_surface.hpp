#pragma once
// Doubled surfaces: the share of a mesh's area that has a second, parallel surface of the same
// orientation a short way behind or in front of it, as a revisit meshed beside the first pass
// leaves (a ghost wall, a ghost road). No ground truth is needed.
//
// The mesh is sampled area-uniformly (sampleMeshUniformly, ghost_density samples per m^2,
// config.seed). A sample p on a triangle of unit normal n (as wound) is doubled if, along d = -n
// or along d = +n, the FIRST surface that a ray from p meets at a distance in [ghost_min,
// ghost_max] has a normal within ghost_angle of n (the same orientation: both passes see a
// surface from the same side), and the same holds for the rays along d from the four points
// p +- ghost_patch t1, p +- ghost_patch t2 (t1, t2 an orthonormal basis of the tangent plane):
// the second surface must cover a disc, not a point. The figure is the share of samples that
// are doubled, in percent: an estimate of the share of area.
//
// Both layers of a doubled stretch count: a wall meshed twice over its whole length gives 100 %,
// and the area fusion would remove is half of doubled_area. What real geometry does not count:
// the two faces of a thin wall, slab or pole (opposite normals; and the first surface behind a
// face is its own back, so a hidden surface beyond it is not reached), parallel surfaces side
// by side (a curb and the road, a recessed window and its facade: no ray along the normal meets
// the other), surfaces farther than ghost_max apart. What still counts: real parallel surfaces of
// the same orientation within [ghost_min, ghost_max] along the normal over at least the patch,
// e.g. a railing in front of a facade; so measure the ground-truth or a single-pass mesh of the
// same place as the floor of the figure.
//
// Rays: Embree (raycast/embree_scene.hpp), in parallel (TBB).

#include <cstddef>

#include "core/triangle_mesh.hpp"
#include "eval/map_metrics.hpp"

namespace lidarmesh {

struct DoubledSurface {
    double percent = 0.0;       // of the samples (the mesh's area)
    double doubled_area = 0.0;  // m^2: percent / 100 * mesh_area
    double mesh_area = 0.0;     // m^2
    std::size_t samples = 0, doubled_samples = 0;
};

// With config's ghost_* settings and seed; ghost_density must be > 0. A mesh without area
// gives zeros.
DoubledSurface evaluateDoubledSurface(const TriangleMesh& mesh, const MapMetricsConfig& config);

}  // namespace lidarmesh
