#include "maps/detail/block_mesher.hpp"

#include <array>

// PCL's marching-cubes tables (Bourke's): edgeTable[cube] has bit e set when edge e crosses
// the surface, triTable[cube] lists the triangles as edge triples, -1 terminated.
#include <pcl/surface/marching_cubes.h>

#include "maps/detail/block_key.hpp"
#include "maps/detail/tsdf_volume.hpp"

namespace lidarmesh::maps_detail {

namespace {

constexpr int kN = TsdfVolume::kBlockSamples;

// PCL's corner order: corner i of the cell at (x, y, z) is at (x, y, z) + kCorner[i].
constexpr std::array<std::array<int, 3>, 8> kCorner{
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}};
// Edge e joins corners kEdge[e][0] and kEdge[e][1]; as (lower corner, axis) for the vertex.
constexpr std::array<std::array<int, 2>, 12> kEdge{{{0, 1},
                                                    {1, 2},
                                                    {3, 2},
                                                    {0, 3},
                                                    {4, 5},
                                                    {5, 6},
                                                    {7, 6},
                                                    {4, 7},
                                                    {0, 4},
                                                    {1, 5},
                                                    {2, 6},
                                                    {3, 7}}};
// The same corners as offsets in the (kN)^3 sample array.
constexpr std::array<int, 8> kCornerOffset{0,  kN* kN,      kN* kN + 1,      1,
                                           kN, kN* kN + kN, kN* kN + kN + 1, kN + 1};
constexpr std::array<int, 12> kEdgeAxis{0, 2, 0, 2, 0, 2, 0, 2, 1, 1, 1, 1};

int sampleIndex(int x, int y, int z) { return (x * kN + y) * kN + z; }

std::uint64_t edgeKey(const Eigen::Vector3i& sample, int axis) {
    return (blockKey(sample.x(), sample.y(), sample.z()) << 2) | static_cast<std::uint64_t>(axis);
}

// One-sample gaps (fill = 1, the common case) without searching: a sample is in such a gap
// along an axis exactly when both its neighbours on that axis are observed. Branch-free in z,
// so it vectorises; the arithmetic is that of the general case below (a = b = 1), so both
// give the same bits.
void fillSingleGaps(const float* distance_in, const float* weight_in, int margin, float min_w,
                    float* distance, float* weight) {
    const int m = kN + 2 * margin;
    const int step[3] = {m * m, m, 1};
    for (int x = 0; x < kN; ++x) {
        for (int y = 0; y < kN; ++y) {
            const int row_in = ((x + margin) * m + (y + margin)) * m + margin;
            const int row = sampleIndex(x, y, 0);
            for (int z = 0; z < kN; ++z) {
                const int j = row_in + z;
                float sum = 0.0F, axes = 0.0F;
                for (const int s : step) {
                    const bool gap = weight_in[j - s] >= min_w && weight_in[j + s] >= min_w;
                    const float da = distance_in[j - s], db = distance_in[j + s];
                    sum += gap ? da + (db - da) * 0.5F : 0.0F;
                    axes += gap ? 1.0F : 0.0F;
                }
                const bool observed = weight_in[j] >= min_w;
                const bool filled = !observed && axes > 0.0F;
                distance[row + z] = filled ? sum / axes : distance_in[j];
                weight[row + z] = filled ? min_w : weight_in[j];
            }
        }
    }
}

// The block's (kN)^3 samples out of the read with `margin`, unobserved ones filled as the
// header says.
void coreSamples(const float* distance_in, const float* weight_in, int margin, float min_w,
                 int fill, float* distance, float* weight) {
    if (fill == 1) {
        fillSingleGaps(distance_in, weight_in, margin, min_w, distance, weight);
        return;
    }
    const int m = kN + 2 * margin;
    auto in = [&](int x, int y, int z) {
        return ((x + margin) * m + (y + margin)) * m + z + margin;
    };
    for (int x = 0; x < kN; ++x) {
        for (int y = 0; y < kN; ++y) {
            for (int z = 0; z < kN; ++z) {
                const int i = sampleIndex(x, y, z), j = in(x, y, z);
                distance[i] = distance_in[j];
                weight[i] = weight_in[j];
                if (fill <= 0 || weight[i] >= min_w) continue;
                int axes = 0;
                float sum = 0.0F;
                for (int axis = 0; axis < 3; ++axis) {
                    const int dx = axis == 0, dy = axis == 1, dz = axis == 2;
                    // The nearest observed sample on each side, the gap at most `fill` wide.
                    int a = 1, b = 1;
                    while (a <= fill && weight_in[in(x - a * dx, y - a * dy, z - a * dz)] < min_w)
                        ++a;
                    while (b <= fill && weight_in[in(x + b * dx, y + b * dy, z + b * dz)] < min_w)
                        ++b;
                    if (a + b - 1 > fill) continue;
                    const float da = distance_in[in(x - a * dx, y - a * dy, z - a * dz)];
                    const float db = distance_in[in(x + b * dx, y + b * dy, z + b * dz)];
                    ++axes;
                    sum += da + (db - da) * static_cast<float>(a) / static_cast<float>(a + b);
                }
                if (axes == 0) continue;
                distance[i] = sum / static_cast<float>(axes);
                weight[i] = min_w;
            }
        }
    }
}

}  // namespace

BlockMesh meshBlock(const Eigen::Vector3i& block, const float* distance_in, const float* weight_in,
                    int margin, double voxel_size, double min_weight, int fill) {
    BlockMesh out;
    float distance[kN * kN * kN], weight[kN * kN * kN];
    coreSamples(distance_in, weight_in, margin, static_cast<float>(min_weight), fill, distance,
                weight);
    // No observed sample on each side of the zero level: no surface (a quarter of the blocks
    // a scan updates are free space or behind a surface).
    bool negative = false, positive = false;
    for (int i = 0; i < kN * kN * kN; ++i) {
        if (weight[i] < static_cast<float>(min_weight)) continue;
        (distance[i] < 0.0F ? negative : positive) = true;
    }
    out.signs = static_cast<std::uint8_t>((negative ? 1 : 0) | (positive ? 2 : 0));
    if (!negative || !positive) return out;
    // Vertex of each edge (lower sample, axis) of the block's cells, -1 = none yet.
    std::array<int, kN * kN * kN * 3> vertex_of_edge;
    vertex_of_edge.fill(-1);
    const Eigen::Vector3i base = block * kBlockSize;
    const auto min_w = static_cast<float>(min_weight);

    auto vertexOn = [&](int x, int y, int z, int e) {
        const auto& c0 = kCorner[kEdge[e][0]];
        const int lx = x + c0[0], ly = y + c0[1], lz = z + c0[2];
        const int axis = kEdgeAxis[e];
        int& v = vertex_of_edge[sampleIndex(lx, ly, lz) * 3 + axis];
        if (v >= 0) return v;
        const int a = sampleIndex(lx, ly, lz);
        const int b = sampleIndex(lx + (axis == 0), ly + (axis == 1), lz + (axis == 2));
        const double da = distance[a], db = distance[b];
        const double t = da / (da - db);
        const Eigen::Vector3i sample = base + Eigen::Vector3i(lx, ly, lz);
        Eigen::Vector3d p = sample.cast<double>();
        p[axis] += t;
        v = static_cast<int>(out.mesh.vertices.size());
        out.mesh.vertices.push_back(p * voxel_size);
        out.edge_keys.push_back(edgeKey(sample, axis));
        return v;
    };

    for (int x = 0; x < kBlockSize; ++x) {
        for (int y = 0; y < kBlockSize; ++y) {
            for (int z = 0; z < kBlockSize; ++z) {
                // The sign pattern first: most cells lie on one side of the surface.
                const int lowest = sampleIndex(x, y, z);
                int cube = 0;
                for (int i = 0; i < 8; ++i) {
                    cube |= (distance[lowest + kCornerOffset[i]] < 0.0F ? 1 : 0) << i;
                }
                if (pcl::edgeTable[cube] == 0) continue;
                bool observed = true;
                for (int i = 0; i < 8; ++i) observed &= weight[lowest + kCornerOffset[i]] >= min_w;
                if (!observed) continue;
                const int* tri = pcl::triTable[cube];
                for (int k = 0; tri[k] != -1; k += 3) {
                    // With PCL's corner order the tables wind the triangles so that their
                    // normals point to the positive side, free space.
                    const int v0 = vertexOn(x, y, z, tri[k]);
                    const int v1 = vertexOn(x, y, z, tri[k + 1]);
                    const int v2 = vertexOn(x, y, z, tri[k + 2]);
                    const Eigen::Vector3d& p0 = out.mesh.vertices[v0];
                    const Eigen::Vector3d n =
                        (out.mesh.vertices[v1] - p0).cross(out.mesh.vertices[v2] - p0);
                    // A sample exactly on the surface collapses a triangle: it adds nothing.
                    if (n.squaredNorm() == 0.0) continue;
                    out.mesh.triangles.emplace_back(v0, v1, v2);
                }
            }
        }
    }
    // Held while the block is in the window: no spare capacity (push_back's growth was a
    // third of the blocks' memory), and no triangle normals (the scene computes its planes,
    // the welded mesh its normals).
    out.mesh.vertices.shrink_to_fit();
    out.mesh.triangles.shrink_to_fit();
    out.edge_keys.shrink_to_fit();
    return out;
}

}  // namespace lidarmesh::maps_detail
