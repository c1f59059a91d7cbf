#pragma once
// Marching cubes (Lorensen & Cline, SIGGRAPH 1987) of one TSDF block: the zero level in the
// cells whose lowest sample is in the block, read with one layer of the neighbours above
// (TsdfVolume::readBlock). Every cell belongs to exactly one block and a vertex on an edge is
// interpolated from that edge's samples alone, lower sample first, so two blocks compute
// bit-identical vertices on the faces they share: their union has no gap and no doubled wall.
// Each vertex carries the key of its edge (global sample index and axis), under which the
// global mesh welds the blocks' copies.
//
// A cell is meshed only if all 8 samples weigh >= min_weight: elsewhere the background
// (+truncation) of unobserved samples would meet observed negative distances behind a surface
// and add a false sheet there. With fill = k > 0, an unobserved sample in a gap of at most k
// samples between two observed ones along an axis first takes their linear interpolation
// (averaged over the axes where it is in such a gap; from the observed samples only, so two
// blocks fill a shared sample alike): it closes the gaps that far-range rings, 0.3-0.6 m
// apart at 40 m, leave between their rays. Only interpolation: taking the
// mean of any observed neighbour copied a grazing ray's along-ray distances sideways, a false
// sheet facing the sensor at every hit, and on the mesh of the first scan the odometry lost
// track (0.9 m off at frame 1).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::maps_detail {

struct BlockMesh {
    TriangleMesh mesh;                     // world frame, wound towards free space, no normals
    std::vector<std::uint64_t> edge_keys;  // per vertex
    std::uint8_t signs = 0;  // of the observed samples: bit 0 negative, bit 1 positive

    std::size_t memoryBytes() const {
        return mesh.memoryBytes() + edge_keys.size() * sizeof(std::uint64_t);
    }
};

// `distance` and `weight` as TsdfVolume::readBlock fills them for block `block` with
// `margin` (>= fill).
BlockMesh meshBlock(const Eigen::Vector3i& block, const float* distance, const float* weight,
                    int margin, double voxel_size, double min_weight, int fill = 0);

}  // namespace lidarmesh::maps_detail
