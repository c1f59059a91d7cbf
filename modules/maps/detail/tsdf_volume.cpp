#include "maps/detail/tsdf_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <unordered_map>

#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Clip.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/voxel_table.hpp"

namespace lidarmesh::maps_detail {

namespace {

void initializeOpenVdb() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

// The weight of a sample `sdf` in front of (> 0) or behind (< 0) the measured point. Linear:
// full weight up to one voxel behind the surface, then falling to 0 at -truncation (the
// linear drop-off of Bylow et al., "Real-Time Camera Tracking and 3D Reconstruction Using
// Signed Distance Functions", RSS 2013): the far side of a thin object counts less.
float sampleWeight(float sdf, const TsdfParams& p) {
    if (!p.linear_weighting) return 1.0F;
    const auto epsilon = static_cast<float>(p.voxel_size);
    const auto truncation = static_cast<float>(p.truncation);
    if (sdf >= -epsilon) return 1.0F;
    return std::max(0.0F, (truncation + sdf) / (truncation - epsilon));
}

// The samples along one ray that projective integration updates, each with its truncated
// distance d and weight w: from depth - extent to depth + extent along the ray, extent being
// the truncation (over the incidence cosine, with a normal and min_cosine < 1).
class RayTracer {
public:
    RayTracer(const TsdfParams& params, const Eigen::Vector3d& origin)
        : p_(params),
          origin_(origin),
          // In index space a sample (i, j, k) is at (i, j, k); the DDA visits the cells
          // [i, i+1), so the ray is shifted by half a voxel to visit the samples nearest to it.
          eye_(origin.x() / params.voxel_size + 0.5, origin.y() / params.voxel_size + 0.5,
               origin.z() / params.voxel_size + 0.5) {}

    template <class Emit>
    void trace(const Eigen::Vector3d& point, const Eigen::Vector3d* normal, Emit&& emit) const {
        const double vs = p_.voxel_size;
        const double truncation = p_.truncation;
        const Eigen::Vector3d ray = point - origin_;
        const double depth = ray.norm();
        const Eigen::Vector3d dir = ray / depth;
        double cosine = 1.0;  // of the incidence angle, when the point has a normal
        if (normal) {
            const double length = normal->norm();
            if (length > 0.0) cosine = std::max(std::abs(normal->dot(dir)) / length, p_.min_cosine);
        }
        const double extent = truncation / cosine;  // along the ray
        if (depth <= extent) return;
        const double t0 = p_.space_carving ? 0.0 : depth - extent;
        const double t1 = depth + extent;
        using Ray = openvdb::math::Ray<double>;
        const Ray index_ray(eye_, openvdb::Vec3d(dir.x(), dir.y(), dir.z()), t0 / vs, t1 / vs);
        openvdb::math::DDA<Ray, 0> dda(index_ray);
        do {
            const openvdb::Coord c = dda.voxel();
            const Eigen::Vector3d sample(c.x() * vs, c.y() * vs, c.z() * vs);
            const double sdf = cosine * (depth - (sample - origin_).dot(dir));
            if (sdf <= -truncation) continue;
            const auto d = static_cast<float>(std::min(truncation, sdf));
            const float w = sampleWeight(static_cast<float>(sdf), p_);
            if (w <= 0.0F) continue;
            emit(c, d, w);
        } while (dda.step());
    }

private:
    const TsdfParams& p_;
    Eigen::Vector3d origin_;
    openvdb::Vec3d eye_;
};

// One sample update of a scan, as the ray tracer emits it.
struct SampleUpdate {
    openvdb::Coord c;
    float d;
    float w;
};

// Rays per parallel tracing task.
constexpr std::size_t kRaysPerTask = 2048;

}  // namespace

// The per-scan buffers of the parallel integration, kept from scan to scan: allocating and
// zeroing them afresh was a third of its time.
struct IntegrationScratch {
    using Leaf = openvdb::FloatGrid::TreeType::LeafNodeType;
    struct LeafUpdates {
        Leaf* distance = nullptr;
        Leaf* weight = nullptr;
        float change = 0.0F;     // largest change of a distance near the surface
        std::uint8_t fresh = 0;  // signs of first-seen samples near the surface (1: -, 2: +)
        // Sides with a changed sample within the reach of a neighbour's cells (bits 0-2: low
        // x, y, z; 3-5: high x, y, z).
        std::uint8_t faces = 0;
    };
    // Leaves fall into kShards by a hash of their key: a leaf's updates all go to one shard.
    static constexpr std::size_t kShards = 64;
    // Per tracing task: its updates by shard, in ray order; the leaves it reached, in order
    // of first reach along its rays (a leaf may repeat).
    std::vector<std::array<std::vector<SampleUpdate>, kShards>> traced;
    std::vector<std::vector<Voxel>> reached;
    std::vector<LeafUpdates> leaves;
    VoxelTable leaf_index{4096};  // leaf coordinate -> index in leaves
    std::vector<Voxel> leaf_coords;
};

struct TsdfVolume::Grids {
    openvdb::FloatGrid::Ptr distance;
    openvdb::FloatGrid::Ptr weight;
    IntegrationScratch scratch;
};

TsdfVolume::TsdfVolume(const TsdfParams& params) : params_(params), grids_(new Grids) {
    initializeOpenVdb();
    const auto transform = openvdb::math::Transform::createLinearTransform(params.voxel_size);
    grids_->distance = openvdb::FloatGrid::create(static_cast<float>(params.truncation));
    grids_->distance->setTransform(transform);
    grids_->distance->setGridClass(openvdb::GRID_LEVEL_SET);
    grids_->weight = openvdb::FloatGrid::create(0.0F);
    grids_->weight->setTransform(transform);
}

TsdfVolume::~TsdfVolume() = default;

void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& origin) {
    auto distance = grids_->distance->getAccessor();
    auto weight = grids_->weight->getAccessor();
    const RayTracer tracer(params_, origin);
    for (const Eigen::Vector3d& p : points) {
        tracer.trace(p, nullptr, [&](const openvdb::Coord& c, float d, float w) {
            const float last_w = weight.getValue(c);
            const float last_d = distance.getValue(c);
            const float new_w = last_w + w;
            distance.setValue(c, (last_d * last_w + d * w) / new_w);
            weight.setValue(c, new_w);
        });
    }
}

// The same weighted averages as above, in three steps: (1) rays traced in parallel, each task
// filing its updates under the shard of their leaf, in ray order; (2) serially, the leaves
// reached created (a table lookup per leaf a ray enters, not per update); (3) shards updated
// in parallel, each from the tasks' lists in task order, so straight in the leaves' buffers.
// Each sample sees its updates in ray order, whatever the thread count: the result is
// bit-identical. (Filing each update under its leaf serially, a counting sort, took a quarter
// of the integration.)
void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Eigen::Vector3d& origin, int margin, BlockChanges& changed) {
    using Leaf = IntegrationScratch::Leaf;
    using LeafUpdates = IntegrationScratch::LeafUpdates;
    constexpr std::size_t kShards = IntegrationScratch::kShards;
    IntegrationScratch& scratch = grids_->scratch;
    const bool use_normals = params_.min_cosine < 1.0 && normals.size() == points.size();
    const RayTracer tracer(params_, origin);
    auto shardOf = [](const Voxel& leaf) {
        const auto h =
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(leaf.x())) * 73856093u) ^
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(leaf.y())) * 19349669u) ^
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(leaf.z())) * 83492791u);
        return static_cast<std::size_t>((h * 0x9E3779B97F4A7C15ull) >> 58);  // 64 shards
    };
    static_assert(kShards == 64, "shardOf keeps 6 bits");
    std::vector<LeafUpdates>& leaves = scratch.leaves;
    VoxelTable& leaf_index = scratch.leaf_index;
    for (const Voxel& v : scratch.leaf_coords) leaf_index.erase(v);
    scratch.leaf_coords.clear();
    leaves.clear();
    // (2) and (3) for the `tasks` of a round.
    // A sample farther than a cell diagonal from the zero level, before and after, on the same
    // side, moves no vertex: its change does not count (see BlockChanges).
    const auto near = static_cast<float>(std::sqrt(3.0) * params_.voxel_size);
    auto updateLeaves = [&](std::size_t tasks) {
        for (std::size_t k = 0; k < tasks; ++k) {
            for (const Voxel& leaf : scratch.reached[k]) {
                const auto [slot, inserted] =
                    leaf_index.insert(leaf, static_cast<std::uint32_t>(leaves.size()));
                if (!inserted) continue;
                // Times kBlockSize, not << kBlockShift: leaves left of the origin are negative,
                // and shifting a negative int left is undefined before C++20.
                const openvdb::Coord c(leaf.x() * kBlockSize, leaf.y() * kBlockSize,
                                       leaf.z() * kBlockSize);
                LeafUpdates l;
                l.distance = grids_->distance->tree().touchLeaf(c);
                l.weight = grids_->weight->tree().touchLeaf(c);
                leaves.push_back(l);
                scratch.leaf_coords.push_back(leaf);
            }
        }
        tbb::parallel_for(std::size_t{0}, kShards, [&](std::size_t shard) {
            constexpr int low = kBlockSize - 1;
            Voxel last(std::numeric_limits<int>::min(), 0, 0);
            LeafUpdates* l = nullptr;
            for (std::size_t k = 0; k < tasks; ++k) {
                for (const SampleUpdate& u : scratch.traced[k][shard]) {
                    const Voxel leaf(u.c.x() >> kBlockShift, u.c.y() >> kBlockShift,
                                     u.c.z() >> kBlockShift);
                    if (leaf != last) {
                        last = leaf;
                        l = &leaves[leaf_index.find(leaf)];
                    }
                    const openvdb::Index at = Leaf::coordToOffset(u.c);
                    const float last_w = l->weight->getValue(at);
                    const float last_d = l->distance->getValue(at);
                    const float new_w = last_w + u.w;
                    const float new_d = (last_d * last_w + u.d * u.w) / new_w;
                    l->distance->setValueOn(at, new_d);
                    l->weight->setValueOn(at, new_w);
                    if (last_w <= 0.0F) {
                        if (std::abs(new_d) < near) l->fresh |= new_d < 0.0F ? 1 : 2;
                    } else if ((new_d < 0.0F) != (last_d < 0.0F) ||
                               std::min(std::abs(new_d), std::abs(last_d)) < near) {
                        l->change = std::max(l->change, std::abs(new_d - last_d));
                    }
                    for (int axis = 0; axis < 3; ++axis) {
                        const int local = u.c[axis] & low;
                        if (local <= margin) l->faces |= static_cast<std::uint8_t>(1 << axis);
                        if (local >= kBlockSize - margin)
                            l->faces |= static_cast<std::uint8_t>(8 << axis);
                    }
                }
            }
        });
    };
    // The rays in rounds of a few tasks a thread, one round after the other (so still in ray
    // order): the buffers hold a round's updates, not the scan's (all at once, 125 MB of a
    // city run's heap); the leaves' changes add up over the rounds.
    const std::size_t tasks_per_round =
        4 * static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    const std::size_t all_tasks = (points.size() + kRaysPerTask - 1) / kRaysPerTask;
    for (std::size_t first = 0; first < all_tasks; first += tasks_per_round) {
        const std::size_t tasks = std::min(tasks_per_round, all_tasks - first);
        if (scratch.traced.size() < tasks) {
            scratch.traced.resize(tasks);
            scratch.reached.resize(tasks);
        }
        tbb::parallel_for(std::size_t{0}, tasks, [&](std::size_t k) {
            auto& out = scratch.traced[k];
            for (auto& shard : out) shard.clear();
            std::vector<Voxel>& reached = scratch.reached[k];
            reached.clear();
            Voxel last(std::numeric_limits<int>::min(), 0, 0);
            std::vector<SampleUpdate>* bucket = nullptr;
            const std::size_t end = std::min(points.size(), (first + k + 1) * kRaysPerTask);
            for (std::size_t i = (first + k) * kRaysPerTask; i < end; ++i) {
                tracer.trace(points[i], use_normals ? &normals[i] : nullptr,
                             [&](const openvdb::Coord& c, float d, float w) {
                                 const Voxel leaf(c.x() >> kBlockShift, c.y() >> kBlockShift,
                                                  c.z() >> kBlockShift);
                                 if (leaf != last) {
                                     last = leaf;
                                     reached.push_back(leaf);
                                     bucket = &out[shardOf(leaf)];
                                 }
                                 bucket->push_back({c, d, w});
                             });
            }
        });
        updateLeaves(tasks);
    }

    // Each leaf, and its neighbours on the sides it touched within their reach (with the
    // leaf's largest change: a bound on the change of the samples they share).
    for (std::size_t index = 0; index < leaves.size(); ++index) {
        const LeafUpdates& l = leaves[index];
        const Eigen::Vector3i& b = scratch.leaf_coords[index];
        for (int s = 0; s < 27; ++s) {
            const Eigen::Vector3i o(s % 3 - 1, (s / 3) % 3 - 1, s / 9 - 1);
            bool reached = true;
            for (int axis = 0; axis < 3; ++axis) {
                if (o[axis] < 0 && !(l.faces & (1 << axis))) reached = false;
                if (o[axis] > 0 && !(l.faces & (8 << axis))) reached = false;
            }
            if (!reached) continue;
            BlockChange& c = changed[blockKey(b.x() + o.x(), b.y() + o.y(), b.z() + o.z())];
            c.change = std::max(c.change, l.change);
            c.fresh |= l.fresh;
        }
    }
}

std::vector<BlockKey> TsdfVolume::blockKeys() const {
    std::vector<BlockKey> keys;
    for (auto leaf = grids_->distance->tree().cbeginLeaf(); leaf; ++leaf) {
        const openvdb::Coord o = leaf->origin();
        keys.push_back(blockKey(o.x() >> kBlockShift, o.y() >> kBlockShift, o.z() >> kBlockShift));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

void TsdfVolume::readBlock(const Eigen::Vector3i& block, int margin, float* distance,
                           float* weight) const {
    using Leaf = openvdb::FloatGrid::TreeType::LeafNodeType;
    const int n = kBlockSamples + 2 * margin;
    const auto background = static_cast<float>(params_.truncation);
    std::fill(distance, distance + n * n * n, background);
    std::fill(weight, weight + n * n * n, 0.0F);
    // The samples [lo, hi] (inclusive), leaf by leaf where each overlaps them; the accessors
    // keep the internal nodes of one probe for the next.
    const openvdb::Coord lo(block.x() * kBlockSize - margin, block.y() * kBlockSize - margin,
                            block.z() * kBlockSize - margin);
    const openvdb::Coord hi = lo.offsetBy(n - 1);
    auto distance_access = grids_->distance->getConstAccessor();
    auto weight_access = grids_->weight->getConstAccessor();
    constexpr int mask = ~(kBlockSize - 1);
    for (int lx = lo.x() & mask; lx <= hi.x(); lx += kBlockSize) {
        for (int ly = lo.y() & mask; ly <= hi.y(); ly += kBlockSize) {
            for (int lz = lo.z() & mask; lz <= hi.z(); lz += kBlockSize) {
                const openvdb::Coord leaf_origin(lx, ly, lz);
                const Leaf* d_leaf = distance_access.probeConstLeaf(leaf_origin);
                const Leaf* w_leaf = weight_access.probeConstLeaf(leaf_origin);
                if (!d_leaf || !w_leaf) continue;
                // A leaf stores z fastest: each (x, y) row of the overlap is one run in both.
                const float* d_values = d_leaf->buffer().data();
                const float* w_values = w_leaf->buffer().data();
                const int z0 = std::max(lz, lo.z());
                const int run = std::min(lz + kBlockSize - 1, hi.z()) - z0 + 1;
                for (int x = std::max(lx, lo.x()); x <= std::min(lx + kBlockSize - 1, hi.x());
                     ++x) {
                    for (int y = std::max(ly, lo.y()); y <= std::min(ly + kBlockSize - 1, hi.y());
                         ++y) {
                        const openvdb::Index from = Leaf::coordToOffset(openvdb::Coord(x, y, z0));
                        const int to = ((x - lo.x()) * n + (y - lo.y())) * n + (z0 - lo.z());
                        std::copy_n(d_values + from, run, distance + to);
                        std::copy_n(w_values + from, run, weight + to);
                    }
                }
            }
        }
    }
}

TriangleMesh TsdfVolume::extractMesh(double min_weight,
                                     const std::optional<Eigen::AlignedBox3d>& region) const {
    openvdb::FloatGrid::ConstPtr grid = grids_->distance;
    if (region) {
        const Eigen::Vector3d lo = region->min(), hi = region->max();
        grid = openvdb::tools::clip(*grids_->distance,
                                    openvdb::BBoxd(openvdb::Vec3d(lo.x(), lo.y(), lo.z()),
                                                   openvdb::Vec3d(hi.x(), hi.y(), hi.z())));
    }
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);

    TriangleMesh mesh;
    mesh.vertices.reserve(points.size());
    std::vector<double> cell_weight(points.size());
    std::vector<bool> keep(points.size());
    auto weight = grids_->weight->getConstAccessor();
    const double vs = params_.voxel_size;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const openvdb::Vec3s& v = points[i];
        mesh.vertices.emplace_back(v.x(), v.y(), v.z());
        // The cell of 8 samples around the vertex.
        const openvdb::Coord base(static_cast<int>(std::floor(v.x() / vs)),
                                  static_cast<int>(std::floor(v.y() / vs)),
                                  static_cast<int>(std::floor(v.z() / vs)));
        float w = std::numeric_limits<float>::max();
        for (int k = 0; k < 8; ++k) {
            w = std::min(w, weight.getValue(base.offsetBy(k & 1, (k >> 1) & 1, (k >> 2) & 1)));
        }
        cell_weight[i] = w;
        keep[i] = w >= min_weight;
    }
    // volumeToMesh winds its polygons so that their normals point to the negative side;
    // reversing them makes the normals point to free space (positive distances).
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    for (const auto& t : triangles) mesh.triangles.emplace_back(t[2], t[1], t[0]);
    for (const auto& q : quads) {
        mesh.triangles.emplace_back(q[2], q[1], q[0]);
        mesh.triangles.emplace_back(q[3], q[2], q[0]);
    }
    mesh.vertex_attributes["weight"] = std::move(cell_weight);
    mesh.keepVertices(keep);
    mesh.removeUnreferencedVertices();
    mesh.computeTriangleNormals();
    mesh.computeVertexNormals();
    return mesh;
}

void TsdfVolume::removeBlocks(const std::vector<BlockKey>& keys) {
    using Leaf = openvdb::FloatGrid::TreeType::LeafNodeType;
    const auto background = static_cast<float>(params_.truncation);
    for (const BlockKey key : keys) {
        const Eigen::Vector3i b = blockCoord(key) * kBlockSize;
        const openvdb::Coord origin(b.x(), b.y(), b.z());
        delete grids_->distance->tree().stealNode<Leaf>(origin, background, false);
        delete grids_->weight->tree().stealNode<Leaf>(origin, 0.0F, false);
    }
}

void TsdfVolume::prune(double min_weight) {
    auto distance = grids_->distance->getAccessor();
    std::vector<openvdb::Coord> drop;
    for (auto it = grids_->weight->cbeginValueOn(); it.test(); ++it) {
        if (*it < min_weight) drop.push_back(it.getCoord());
    }
    auto weight = grids_->weight->getAccessor();
    for (const openvdb::Coord& c : drop) {
        distance.setValueOff(c, static_cast<float>(params_.truncation));
        weight.setValueOff(c, 0.0F);
    }
    openvdb::tools::pruneInactive(grids_->distance->tree());
    openvdb::tools::pruneInactive(grids_->weight->tree());
}

std::optional<double> TsdfVolume::signedDistance(const Eigen::Vector3d& p,
                                                 double min_weight) const {
    const double vs = params_.voxel_size;
    const Eigen::Vector3d x = p / vs;
    const Eigen::Vector3d f = x.array().floor();
    const Eigen::Vector3d t = x - f;
    const openvdb::Coord base(static_cast<int>(f.x()), static_cast<int>(f.y()),
                              static_cast<int>(f.z()));
    auto distance = grids_->distance->getConstAccessor();
    auto weight = grids_->weight->getConstAccessor();
    double value = 0.0;
    for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        const openvdb::Coord c = base.offsetBy(dx, dy, dz);
        if (weight.getValue(c) < min_weight) return std::nullopt;
        const double w =
            (dx ? t.x() : 1.0 - t.x()) * (dy ? t.y() : 1.0 - t.y()) * (dz ? t.z() : 1.0 - t.z());
        value += w * distance.getValue(c);
    }
    return value;
}

std::size_t TsdfVolume::activeVoxels() const {
    return static_cast<std::size_t>(grids_->distance->activeVoxelCount());
}

std::size_t TsdfVolume::distanceBytes() const {
    return static_cast<std::size_t>(grids_->distance->memUsage());
}

std::size_t TsdfVolume::weightBytes() const {
    return static_cast<std::size_t>(grids_->weight->memUsage());
}

}  // namespace lidarmesh::maps_detail
