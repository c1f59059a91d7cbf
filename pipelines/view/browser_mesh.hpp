#pragma once
// A run's mesh as the page draws it: decimated within a bound by `lidarmesh decimate`'s code
// (fusion/mesh_decimation.hpp), cut into square x-y tiles that the page fetches one by one (it
// draws the first ones while the others come), each vertex with its distance to the
// ground-truth points where the data has them (as scripts/render_mesh_errors.py measures the
// mesh: the nearest ground-truth point).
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

struct BrowserMeshOptions {
    double max_error = 0.02;  // decimation bound [m]; 0 = weld only
    double tile = 32.0;       // tile edge [m]
};

struct BrowserMesh {
    std::string stamp;  // of the file it was made from (run_files.hpp fileStamp)
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::size_t input_triangles = 0, triangles = 0, vertices = 0;
    bool has_error = false;
    double error_max = 0.0;  // the largest vertex error [m]
    double seconds = 0.0;    // to read, decimate, measure and tile it
    std::vector<std::string> tiles;  // encoded as above
};

// `mesh` decimated, measured against `ground_truth` (may be empty) and tiled.
BrowserMesh makeBrowserMesh(const TriangleMesh& mesh,
                            const std::vector<Eigen::Vector3d>& ground_truth,
                            const BrowserMeshOptions& options);

// The points of a point map (map.ply), relative to origin, as float32 x y z.
std::string encodePoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin);

}  // namespace lidarmesh::view
