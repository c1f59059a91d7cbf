#pragma once
// The dense ground-truth cloud of a simulated sequence, as Mai City ships one: points spread
// uniformly over the parts of the world mesh that the sensor actually saw.
//
// "Seen" is tracked per (cell, triangle): every ray hit marks the cube of side `cell` around
// it on the triangle it hit, and remembers where the ray came from. Sampling puts a square
// lattice of pitch `spacing` in each marked triangle's plane (anchored at its first vertex),
// keeps the lattice points inside the triangle and the cell, and of those the ones that a
// straight line reaches from one of the remembered origins: parts of a marked triangle hidden
// behind other geometry (under a curb, inside a wall) stay out. Every point is on its triangle
// by construction.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "raycast/embree_scene.hpp"
#include "sim/sensor_model.hpp"

namespace lidarmesh::sim {

struct GroundTruthCloud {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;  // of the triangle each point lies on
    std::vector<int> triangles;
};

class ObservedSurface {
public:
    explicit ObservedSurface(double cell_size);

    // Marks the cells and triangles of one frame's hits.
    void add(const std::vector<SurfaceHit>& hits, int frame);
    std::size_t numCells() const { return cells_.size(); }

    // `mesh` must be the mesh `scene` was built from; points farther than `max_range` from
    // every origin of their cell are not kept.
    GroundTruthCloud sample(const TriangleMesh& mesh, const EmbreeScene& scene, double spacing,
                            double max_range) const;

private:
    struct Key {
        std::int32_t x, y, z, triangle;
        bool operator==(const Key& o) const {
            return x == o.x && y == o.y && z == o.z && triangle == o.triangle;
        }
        bool operator<(const Key& o) const;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    // A few origins from different frames, so that a point hidden from one is still found.
    static constexpr int kOrigins = 3;
    struct Cell {
        Eigen::Vector3d origins[kOrigins];
        int count = 0;
        int last_frame = -1;
    };
    Key keyOf(const Eigen::Vector3d& p, int triangle) const;

    double cell_size_;
    std::unordered_map<Key, Cell, KeyHash> cells_;
};

}  // namespace lidarmesh::sim
