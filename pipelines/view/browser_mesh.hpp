#pragma once
// A run's mesh as the page draws it, at two levels of detail, cut into square x-y tiles that
// the page fetches a few at a time and draws as they come:
// - coarse: the vertices clustered on a grid (`coarse_cell`, 0.4 m, coarser until the mesh
//   has at most `coarse_triangles`): made in a second or less for a 600-frame drive, so the
//   page shows the map at once, and drawn while the camera moves;
// - fine: decimated within a bound by `lidarmesh decimate`'s code (fusion/mesh_decimation.hpp),
//   made in the background after the coarse level (seconds for a large mesh), drawn when
//   the camera stops.
// Each vertex carries its distance to the ground-truth points where the data has them (as
// scripts/render_mesh_errors.py measures the mesh: the nearest ground-truth point), up to
// kErrorCap, where the page's colours saturate.
//
// A tile on the wire, little endian: uint32 vertex count V, uint32 triangle count T,
// uint32 1 if errors follow (else 0); float32 x y z [V], float32 error [V] if any,
// uint32 indices [3T]. Positions are relative to `origin` (float32 keeps mm within 10 km
// of it, where the map's own coordinates may be far from 0).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::view {

class CappedNearest;

// Errors at and above this distance are sent as this distance: the page's error colours
// saturate there (web/js/scene_view.js, ERROR_SCALE_M, must agree).
constexpr double kErrorCap = 0.10;  // m

struct BrowserMeshOptions {
    double max_error = 0.02;                // the fine level's decimation bound [m]; 0 = weld only
    double coarse_cell = 0.4;               // the coarse level's finest grid [m]
    std::size_t coarse_triangles = 150000;  // the coarse level's budget (the grid grows to fit)
    double tile = 32.0;                     // tile edge [m]
};

// One level of detail.
struct BrowserMesh {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::size_t input_triangles = 0, triangles = 0, vertices = 0;
    bool has_error = false;
    double seconds = 0.0;            // to simplify, measure and tile it
    std::vector<std::string> tiles;  // encoded as above
};

// The vertices of `mesh` merged per cell of a `cell` grid (at their mean), the triangles that
// keep three distinct vertices kept: a coarse copy in one pass.
TriangleMesh clusterVertices(const TriangleMesh& mesh, double cell);

// The centre of the mesh's bounding box, rounded to metres: the origin both levels share.
Eigen::Vector3d meshOrigin(const TriangleMesh& mesh);

// `simplified` (a level of `input`) measured against the ground truth (`ground_truth` may be
// null) and tiled.
BrowserMesh makeBrowserLevel(const TriangleMesh& input, const TriangleMesh& simplified,
                             const CappedNearest* ground_truth, const Eigen::Vector3d& origin,
                             const BrowserMeshOptions& options);

// The points of a point map (map.ply), relative to origin, as float32 x y z.
std::string encodePoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin);

}  // namespace lidarmesh::view
