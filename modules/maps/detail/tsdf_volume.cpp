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
#include "maps/detail/tsdf_sample.hpp"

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

// One sample update of a scan, as the ray tracer emits it, in the leaf of its run.
struct SampleUpdate {
    float d;
    float w;
    std::uint16_t offset;  // in the leaf (LeafNode::coordToOffset)
};

// Rays per parallel tracing task.
constexpr std::size_t kRaysPerTask = 2048;

}  // namespace

// The per-scan buffers of the parallel integration, kept from scan to scan: allocating and
// zeroing them afresh was a third of its time.
struct IntegrationScratch {
    using Leaf = openvdb::Int32Grid::TreeType::LeafNodeType;
    struct LeafUpdates {
        Leaf* samples = nullptr;
        float change = 0.0F;     // largest change of a distance near the surface
        std::uint8_t fresh = 0;  // signs of first-seen samples near the surface (1: -, 2: +)
        // Sides with a changed sample within the reach of a neighbour's cells (bits 0-2: low
        // x, y, z; 3-5: high x, y, z).
        std::uint8_t faces = 0;
    };
    // Leaves fall into kShards by a hash of their key: a leaf's updates all go to one shard.
    static constexpr std::size_t kShards = 64;
    static constexpr std::uint32_t kNoRun = ~std::uint32_t{0};
    // A tracing task's consecutive updates in one leaf, chained to its next run in the same
    // shard, so a shard reads its own runs only.
    struct UpdateRun {
        Voxel leaf;
        std::uint32_t begin = 0, end = 0;  // in the task's updates
        std::uint32_t next = kNoRun;
    };
    // Per tracing task: its updates and runs in ray order (the runs' leaves, in order of reach
    // along its rays, may repeat), and each shard's first and last run. One flat buffer a task:
    // per-shard buffers kept the capacity of each shard's busiest scan, 45 MB of a city run.
    struct TracedTask {
        std::vector<SampleUpdate> updates;
        std::vector<UpdateRun> runs;
        std::array<std::uint32_t, kShards> first{}, last{};
    };
    std::vector<TracedTask> traced;
    std::vector<LeafUpdates> leaves;
    VoxelTable leaf_index{4096};  // leaf coordinate -> index in leaves
    std::vector<Voxel> leaf_coords;
};

// One grid of packed samples (tsdf_sample.hpp): distance and weight side by side, half the
// memory of a float grid of each, and one leaf to find per update instead of two.
struct TsdfVolume::Grids {
    explicit Grids(float truncation) : codec(truncation) {}
    TsdfSampleCodec codec;
    openvdb::Int32Grid::Ptr samples;
    IntegrationScratch scratch;
};

TsdfVolume::TsdfVolume(const TsdfParams& params)
    : params_(params), grids_(new Grids(static_cast<float>(params.truncation))) {
    initializeOpenVdb();
    grids_->samples = openvdb::Int32Grid::create(grids_->codec.background());
    grids_->samples->setTransform(
        openvdb::math::Transform::createLinearTransform(params.voxel_size));
}

TsdfVolume::~TsdfVolume() = default;

void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& origin) {
    auto samples = grids_->samples->getAccessor();
    const TsdfSampleCodec& codec = grids_->codec;
    const RayTracer tracer(params_, origin);
    for (const Eigen::Vector3d& p : points) {
        tracer.trace(p, nullptr, [&](const openvdb::Coord& c, float d, float w) {
            const TsdfSampleCodec::Packed last = samples.getValue(c);
            const float last_w = codec.weight(last);
            const float new_w = last_w + w;
            samples.setValue(c, codec.pack((codec.distance(last) * last_w + d * w) / new_w, new_w));
        });
    }
}

// The same weighted averages as above, in three steps: (1) rays traced in parallel, each task
// keeping its updates in ray order as runs within one leaf, each run chained to the task's
// next one of the same shard of leaves; (2) serially, the leaves reached created (a table
// lookup per leaf a ray enters, not per update); (3) shards updated in parallel, each along
// its chains in task order, so straight in the leaves' buffers.
// Each sample sees its updates in ray order, whatever the thread count: the result is
// bit-identical. (Filing each update under its leaf serially, a counting sort, took a quarter
// of the integration.)
void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Eigen::Vector3d& origin, int margin, BlockChanges& changed) {
    using Leaf = IntegrationScratch::Leaf;
    using LeafUpdates = IntegrationScratch::LeafUpdates;
    using UpdateRun = IntegrationScratch::UpdateRun;
    using TracedTask = IntegrationScratch::TracedTask;
    constexpr std::size_t kShards = IntegrationScratch::kShards;
    constexpr std::uint32_t kNoRun = IntegrationScratch::kNoRun;
    IntegrationScratch& scratch = grids_->scratch;
    const TsdfSampleCodec& codec = grids_->codec;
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
            for (const UpdateRun& run : scratch.traced[k].runs) {
                const Voxel& leaf = run.leaf;
                const auto [slot, inserted] =
                    leaf_index.insert(leaf, static_cast<std::uint32_t>(leaves.size()));
                if (!inserted) continue;
                // Times kBlockSize, not << kBlockShift: leaves left of the origin are negative,
                // and shifting a negative int left is undefined before C++20.
                const openvdb::Coord c(leaf.x() * kBlockSize, leaf.y() * kBlockSize,
                                       leaf.z() * kBlockSize);
                LeafUpdates l;
                l.samples = grids_->samples->tree().touchLeaf(c);
                leaves.push_back(l);
                scratch.leaf_coords.push_back(leaf);
            }
        }
        tbb::parallel_for(std::size_t{0}, kShards, [&](std::size_t shard) {
            for (std::size_t k = 0; k < tasks; ++k) {
                const TracedTask& task = scratch.traced[k];
                for (std::uint32_t r = task.first[shard]; r != kNoRun; r = task.runs[r].next) {
                    const UpdateRun& run = task.runs[r];
                    LeafUpdates& l = leaves[leaf_index.find(run.leaf)];
                    for (std::uint32_t i = run.begin; i < run.end; ++i) {
                        const SampleUpdate& u = task.updates[i];
                        const TsdfSampleCodec::Packed before = l.samples->getValue(u.offset);
                        const float last_w = codec.weight(before);
                        const float last_d = codec.distance(before);
                        const float new_w = last_w + u.w;
                        const float new_d = (last_d * last_w + u.d * u.w) / new_w;
                        l.samples->setValueOn(u.offset, codec.pack(new_d, new_w));
                        if (last_w <= 0.0F) {
                            if (std::abs(new_d) < near) l.fresh |= new_d < 0.0F ? 1 : 2;
                        } else if ((new_d < 0.0F) != (last_d < 0.0F) ||
                                   std::min(std::abs(new_d), std::abs(last_d)) < near) {
                            l.change = std::max(l.change, std::abs(new_d - last_d));
                        }
                        const openvdb::Coord local = Leaf::offsetToLocalCoord(u.offset);
                        for (int axis = 0; axis < 3; ++axis) {
                            if (local[axis] <= margin)
                                l.faces |= static_cast<std::uint8_t>(1 << axis);
                            if (local[axis] >= kBlockSize - margin)
                                l.faces |= static_cast<std::uint8_t>(8 << axis);
                        }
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
        if (scratch.traced.size() < tasks) scratch.traced.resize(tasks);
        tbb::parallel_for(std::size_t{0}, tasks, [&](std::size_t k) {
            TracedTask& out = scratch.traced[k];
            out.updates.clear();
            out.runs.clear();
            out.first.fill(kNoRun);
            out.last.fill(kNoRun);
            Voxel last(std::numeric_limits<int>::min(), 0, 0);
            const std::size_t end = std::min(points.size(), (first + k + 1) * kRaysPerTask);
            for (std::size_t i = (first + k) * kRaysPerTask; i < end; ++i) {
                tracer.trace(points[i], use_normals ? &normals[i] : nullptr,
                             [&](const openvdb::Coord& c, float d, float w) {
                                 const Voxel leaf(c.x() >> kBlockShift, c.y() >> kBlockShift,
                                                  c.z() >> kBlockShift);
                                 const auto at = static_cast<std::uint32_t>(out.updates.size());
                                 if (leaf != last) {
                                     last = leaf;
                                     if (!out.runs.empty()) out.runs.back().end = at;
                                     const std::size_t shard = shardOf(leaf);
                                     const auto r = static_cast<std::uint32_t>(out.runs.size());
                                     out.runs.push_back({leaf, at, at, kNoRun});
                                     if (out.last[shard] == kNoRun) {
                                         out.first[shard] = r;
                                     } else {
                                         out.runs[out.last[shard]].next = r;
                                     }
                                     out.last[shard] = r;
                                 }
                                 out.updates.push_back(
                                     {d, w, static_cast<std::uint16_t>(Leaf::coordToOffset(c))});
                             });
            }
            if (!out.runs.empty()) {
                out.runs.back().end = static_cast<std::uint32_t>(out.updates.size());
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
    for (auto leaf = grids_->samples->tree().cbeginLeaf(); leaf; ++leaf) {
        const openvdb::Coord o = leaf->origin();
        keys.push_back(blockKey(o.x() >> kBlockShift, o.y() >> kBlockShift, o.z() >> kBlockShift));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

void TsdfVolume::readBlock(const Eigen::Vector3i& block, int margin, float* distance,
                           float* weight) const {
    using Leaf = openvdb::Int32Grid::TreeType::LeafNodeType;
    const TsdfSampleCodec& codec = grids_->codec;
    const int n = kBlockSamples + 2 * margin;
    const auto background = static_cast<float>(params_.truncation);
    std::fill(distance, distance + n * n * n, background);
    std::fill(weight, weight + n * n * n, 0.0F);
    // The samples [lo, hi] (inclusive), leaf by leaf where each overlaps them; the accessors
    // keep the internal nodes of one probe for the next.
    const openvdb::Coord lo(block.x() * kBlockSize - margin, block.y() * kBlockSize - margin,
                            block.z() * kBlockSize - margin);
    const openvdb::Coord hi = lo.offsetBy(n - 1);
    auto access = grids_->samples->getConstAccessor();
    constexpr int mask = ~(kBlockSize - 1);
    for (int lx = lo.x() & mask; lx <= hi.x(); lx += kBlockSize) {
        for (int ly = lo.y() & mask; ly <= hi.y(); ly += kBlockSize) {
            for (int lz = lo.z() & mask; lz <= hi.z(); lz += kBlockSize) {
                const openvdb::Coord leaf_origin(lx, ly, lz);
                const Leaf* leaf = access.probeConstLeaf(leaf_origin);
                if (!leaf) continue;
                // A leaf stores z fastest: each (x, y) row of the overlap is one run.
                const TsdfSampleCodec::Packed* values = leaf->buffer().data();
                const int z0 = std::max(lz, lo.z());
                const int run = std::min(lz + kBlockSize - 1, hi.z()) - z0 + 1;
                for (int x = std::max(lx, lo.x()); x <= std::min(lx + kBlockSize - 1, hi.x());
                     ++x) {
                    for (int y = std::max(ly, lo.y()); y <= std::min(ly + kBlockSize - 1, hi.y());
                         ++y) {
                        const openvdb::Index from = Leaf::coordToOffset(openvdb::Coord(x, y, z0));
                        const int to = ((x - lo.x()) * n + (y - lo.y())) * n + (z0 - lo.z());
                        for (int z = 0; z < run; ++z) {
                            distance[to + z] = codec.distance(values[from + z]);
                            weight[to + z] = codec.weight(values[from + z]);
                        }
                    }
                }
            }
        }
    }
}

TriangleMesh TsdfVolume::extractMesh(double min_weight,
                                     const std::optional<Eigen::AlignedBox3d>& region) const {
    // volumeToMesh reads a float level set: the distances of the leaves that come within a
    // voxel of the region (all without one; the voxel covers clip's rounding to whole
    // samples), which are then clipped to it as before.
    using Leaf = openvdb::Int32Grid::TreeType::LeafNodeType;
    const TsdfSampleCodec& codec = grids_->codec;
    const double vs = params_.voxel_size;
    openvdb::FloatGrid::Ptr grid =
        openvdb::FloatGrid::create(static_cast<float>(params_.truncation));
    grid->setTransform(grids_->samples->transformPtr()->copy());
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    for (auto leaf = grids_->samples->tree().cbeginLeaf(); leaf; ++leaf) {
        if (region) {
            const openvdb::Coord o = leaf->origin();
            const Eigen::Vector3d lo = Eigen::Vector3d(o.x(), o.y(), o.z()) * vs;
            const Eigen::AlignedBox3d box(lo - Eigen::Vector3d::Constant(vs),
                                          lo + Eigen::Vector3d::Constant((Leaf::DIM + 1) * vs));
            if (!box.intersects(*region)) continue;
        }
        auto* out = grid->tree().touchLeaf(leaf->origin());
        for (openvdb::Index i = 0; i < Leaf::SIZE; ++i) {
            out->setValueOnly(i, codec.distance(leaf->getValue(i)));
        }
        out->setValueMask(leaf->getValueMask());
    }
    if (region) {
        const Eigen::Vector3d lo = region->min(), hi = region->max();
        grid = openvdb::tools::clip(*grid, openvdb::BBoxd(openvdb::Vec3d(lo.x(), lo.y(), lo.z()),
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
    auto samples = grids_->samples->getConstAccessor();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const openvdb::Vec3s& v = points[i];
        mesh.vertices.emplace_back(v.x(), v.y(), v.z());
        // The cell of 8 samples around the vertex.
        const openvdb::Coord base(static_cast<int>(std::floor(v.x() / vs)),
                                  static_cast<int>(std::floor(v.y() / vs)),
                                  static_cast<int>(std::floor(v.z() / vs)));
        float w = std::numeric_limits<float>::max();
        for (int k = 0; k < 8; ++k) {
            w = std::min(
                w,
                codec.weight(samples.getValue(base.offsetBy(k & 1, (k >> 1) & 1, (k >> 2) & 1))));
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
    using Leaf = openvdb::Int32Grid::TreeType::LeafNodeType;
    const TsdfSampleCodec::Packed background = grids_->codec.background();
    for (const BlockKey key : keys) {
        const Eigen::Vector3i b = blockCoord(key) * kBlockSize;
        const openvdb::Coord origin(b.x(), b.y(), b.z());
        delete grids_->samples->tree().stealNode<Leaf>(origin, background, false);
    }
}

void TsdfVolume::prune(double min_weight) {
    const TsdfSampleCodec& codec = grids_->codec;
    std::vector<openvdb::Coord> drop;
    for (auto it = grids_->samples->cbeginValueOn(); it.test(); ++it) {
        if (codec.weight(*it) < min_weight) drop.push_back(it.getCoord());
    }
    auto samples = grids_->samples->getAccessor();
    for (const openvdb::Coord& c : drop) samples.setValueOff(c, codec.background());
    openvdb::tools::pruneInactive(grids_->samples->tree());
}

std::optional<double> TsdfVolume::signedDistance(const Eigen::Vector3d& p,
                                                 double min_weight) const {
    const double vs = params_.voxel_size;
    const Eigen::Vector3d x = p / vs;
    const Eigen::Vector3d f = x.array().floor();
    const Eigen::Vector3d t = x - f;
    const openvdb::Coord base(static_cast<int>(f.x()), static_cast<int>(f.y()),
                              static_cast<int>(f.z()));
    const TsdfSampleCodec& codec = grids_->codec;
    auto samples = grids_->samples->getConstAccessor();
    double value = 0.0;
    for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        const openvdb::Coord c = base.offsetBy(dx, dy, dz);
        const TsdfSampleCodec::Packed sample = samples.getValue(c);
        if (codec.weight(sample) < min_weight) return std::nullopt;
        const double w =
            (dx ? t.x() : 1.0 - t.x()) * (dy ? t.y() : 1.0 - t.y()) * (dz ? t.z() : 1.0 - t.z());
        value += w * codec.distance(sample);
    }
    return value;
}

std::size_t TsdfVolume::activeVoxels() const {
    return static_cast<std::size_t>(grids_->samples->activeVoxelCount());
}

std::size_t TsdfVolume::gridBytes() const {
    return static_cast<std::size_t>(grids_->samples->memUsage());
}

}  // namespace lidarmesh::maps_detail
