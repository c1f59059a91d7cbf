#pragma once
// A mesh's bytes split as PUMA counts them (Fig. 4 and its reference code: vertices x 3 x float64 +
// triangles x 3 x int32) and the rest lidarmesh stores with it (normals, vertex attributes).
// The two add up to TriangleMesh::memoryBytes().

#include <cstddef>
#include <cstdint>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::maps_detail {

struct MeshMemory {
    std::size_t geometry = 0;
    std::size_t attributes = 0;

    static MeshMemory of(const TriangleMesh& mesh) {
        MeshMemory m;
        m.geometry = mesh.vertices.size() * 3 * sizeof(double) +
                     mesh.triangles.size() * 3 * sizeof(std::int32_t);
        m.attributes = mesh.memoryBytes() - m.geometry;
        return m;
    }
};

}  // namespace lidarmesh::maps_detail
