#pragma once
// A global mesh made compact with a bounded geometric error: bit-identical vertices welded,
// then near-planar regions decimated by quadric-error edge collapse (Garland & Heckbert,
// SIGGRAPH 1997) with meshoptimizer's meshopt_simplify, the open borders locked so that
// windows and blocks that meet stay welded where they meet.
//
// Why meshoptimizer: Debian's libmeshoptimizer-dev is a small, dependency-free C library whose
// simplifier collapses edges onto existing vertices (so the kept vertices, and their
// attributes, are the input's own) and takes an error target; Open3D's
// simplify_quadric_decimation takes a triangle count only, and PCL's VTK-based decimation
// brings VTK's mesh types into the core of the map.
//
// meshopt_simplify's error is its quadric estimate, not a distance: the result is checked by
// measuring the symmetric Hausdorff distance between input and output on samples (vertices,
// edge midpoints and centroids of each mesh, against the other's triangles), and the
// simplification is repeated with half the target until the measured distance is within
// `max_error`. The first target is half the bound: at the bound itself the result missed it in
// 193 of 219 tiles of a 150-frame city mesh (by 1.5x at the median). This is done tile by tile (columns `tile` metres square, in parallel, each tile's
// cut locked like a border), because on a mapped surface a few folds and specks, where the quadrics
// underestimate, exceed any target (measured on a 10-scan TSDF mesh: 2.4-5 cm at targets from 1 cm
// down to 0.2 mm): after 6 halvings their tile is split into quarters, each decimated on its
// own, down to 1 m, so a fold keeps a square metre or two undecimated, not the whole mesh.

#include <cstddef>

#include "core/config.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

struct MeshDecimationConfig : lidarmesh::Config<MeshDecimationConfig> {
    double max_error = 0.01;  // metres; 0 = weld only
    double tile = 8.0;        // metres
    template <class V>
    void fields(V& v) {
        v("max_error", max_error,
          "largest distance between the decimated and the input surface [m], 0 = weld only");
        v("tile", tile, "edge of the square columns decimated (and checked) one by one [m]");
    }
    void validate(const ConfigNode& node) const {
        require(max_error >= 0.0, node, "max_error", ">= 0 m", max_error);
        require(tile > 0.0, node, "tile", "> 0 m", tile);
    }
};

struct MeshDecimationReport {
    std::size_t input_vertices = 0, input_triangles = 0;
    std::size_t welded_vertices = 0;  // after welding
    std::size_t output_vertices = 0, output_triangles = 0;
    double measured_error = 0.0;  // symmetric Hausdorff distance on the samples [m]
    int attempts = 0;             // most simplifications a tile ran (0 with max_error 0)
    std::size_t tiles = 0;        // tiles decimated one by one (a split tile: its quarters)
    std::size_t tiles_kept = 0;   // of those, kept as they were (no target met the bound)
};

// Merges vertices with bit-identical positions (the first one's attributes and normal are
// kept) and drops the triangles that become degenerate or repeat one already kept.
TriangleMesh weldVertices(const TriangleMesh& mesh);

// weldVertices, then decimation within config.max_error (see above). Triangle normals, and
// vertex normals if the input had them, are recomputed; other per-vertex attributes follow
// their vertices.
TriangleMesh decimateMesh(const TriangleMesh& mesh, const MeshDecimationConfig& config,
                          MeshDecimationReport* report = nullptr);

// The largest distance from a sample of `from` (its vertices, edge midpoints and triangle
// centroids) to the surface of `to`, or +infinity if some sample is farther than `limit`
// (the search stops there).
double sampledDistance(const TriangleMesh& from, const TriangleMesh& to, double limit);

}  // namespace lidarmesh
