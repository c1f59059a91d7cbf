#include "maps/block_mesh_map.hpp"

#include <algorithm>
#include <chrono>
#include <unordered_set>

#include <tbb/parallel_for.h>

#include "core/scan_filters.hpp"
#include "maps/detail/block_mesher.hpp"
#include "maps/detail/tsdf_volume.hpp"
#include "raycast/embree_block_scene.hpp"

namespace lidarmesh {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using maps_detail::blockCoord;
using maps_detail::BlockKey;
using maps_detail::blockKey;

}  // namespace

struct BlockMeshMap::Chunk {
    unsigned id = 0;         // geometry id in the scene
    Eigen::Vector3d centre;  // world frame
    bool attached = false;   // in the scene
};

void BlockMeshMap::Config::validate(const ConfigNode& node) const {
    require(voxel_size > 0.0, node, "voxel_size", "> 0", voxel_size);
    require(truncation >= 1.0, node, "truncation", ">= 1 voxel", truncation);
    require(min_cosine > 0.0 && min_cosine <= 1.0, node, "min_cosine", "in (0, 1]", min_cosine);
    require(min_weight > 0.0, node, "min_weight", "> 0 (unobserved samples weigh 0)", min_weight);
    require(integration_voxel >= 0.0, node, "integration_voxel", ">= 0", integration_voxel);
    require(max_range >= 0.0, node, "max_range", ">= 0", max_range);
    require(fill_holes >= 0 && fill_holes <= 3, node, "fill_holes", "0 (off) to 3 samples",
            fill_holes);
    require(remesh_tolerance >= 0.0, node, "remesh_tolerance", ">= 0", remesh_tolerance);
    const bool power_of_two = scene_chunk >= 1 && (scene_chunk & (scene_chunk - 1)) == 0;
    require(power_of_two && scene_chunk <= 16, node, "scene_chunk", "1, 2, 4, 8 or 16",
            scene_chunk);
    require(target_range >= 0.0, node, "target_range", ">= 0", target_range);
    require(threads >= 0, node, "threads", ">= 0", threads);
}

BlockMeshMap::BlockMeshMap(const Config& config) : config_(config) {
    maps_detail::TsdfParams p;
    p.voxel_size = config.voxel_size;
    p.truncation = config.truncation * config.voxel_size;
    p.linear_weighting = config.weighting == "linear";
    p.min_cosine = config.min_cosine;
    volume_ = std::make_unique<maps_detail::TsdfVolume>(p);
    arena_ = config.threads > 0 ? std::make_unique<tbb::task_arena>(config.threads)
                                : std::make_unique<tbb::task_arena>();
    chunk_shift_ = 0;
    while ((1 << chunk_shift_) < config.scene_chunk) ++chunk_shift_;
}

BlockMeshMap::~BlockMeshMap() = default;

void BlockMeshMap::integrate(const Scan& scan, const SE3& pose) {
    origin_ = pose * scan.origin;
    // Embree's float coordinates are relative to the first sensor position.
    if (!scene_) scene_ = std::make_shared<EmbreeBlockScene>(origin_);

    const auto start = std::chrono::steady_clock::now();
    Scan input = config_.max_range > 0.0 ? cropRange(scan, 0.0, config_.max_range) : scan;
    if (config_.integration_voxel > 0.0) input = voxelDownsample(input, config_.integration_voxel);
    const bool with_normals = input.hasNormals() && config_.min_cosine < 1.0;
    std::vector<Eigen::Vector3d> points(input.size()), normals;
    for (std::size_t i = 0; i < input.size(); ++i) points[i] = pose * input.points[i];
    if (with_normals) {
        normals.resize(input.size());
        for (std::size_t i = 0; i < input.size(); ++i)
            normals[i] = pose.rotation() * input.normals[i];
    }
    maps_detail::TsdfVolume::BlockChanges changed;
    arena_->execute([&] { volume_->integrate(points, normals, origin_, margin(), changed); });
    // Due: blocks whose summed change reached the tolerance (all, at 0), and blocks without a
    // surface that now have samples of both signs. Due blocks outside the ray-cast window wait
    // (as kDue) until their chunk enters it or finish(): nothing casts rays on them before.
    for (const auto& [key, c] : changed) {
        float& sum = pending_[key];
        sum += c.change;
        bool surface_may_appear = false;
        if (c.fresh != 0 && blocks_.count(key) == 0) {
            const auto it = empty_signs_.find(key);
            const std::uint8_t had = it == empty_signs_.end() ? 0 : it->second;
            surface_may_appear = (had | c.fresh) == 3 || it == empty_signs_.end();
        }
        if (surface_may_appear) sum = kDue;
    }
    std::vector<BlockKey> due;
    for (const auto& [key, sum] : pending_) {
        if (sum >= config_.remesh_tolerance && inWindow(chunkCentre(chunkOf(key)))) {
            due.push_back(key);
        }
    }
    for (const BlockKey key : due) pending_.erase(key);
    integration_ms_ = msSince(start);
    update(due);
    ++version_;
}

void BlockMeshMap::update(const std::vector<BlockKey>& keys_in) {
    // Re-mesh, in parallel: each block reads the field and writes its own mesh.
    auto start = std::chrono::steady_clock::now();
    std::vector<BlockKey> keys = keys_in;
    std::sort(keys.begin(), keys.end());
    std::vector<maps_detail::BlockMesh> meshes(keys.size());
    arena_->execute([&] {
        tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
            constexpr int n = maps_detail::TsdfVolume::kBlockSamples + 6;
            float distance[n * n * n], weight[n * n * n];
            const Eigen::Vector3i b = blockCoord(keys[i]);
            volume_->readBlock(b, margin(), distance, weight);
            meshes[i] = maps_detail::meshBlock(b, distance, weight, margin(), config_.voxel_size,
                                               config_.min_weight, config_.fill_holes);
        });
    });
    std::unordered_set<BlockKey> dirty_chunks;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const bool had = blocks_.erase(keys[i]) > 0;
        const bool has = !meshes[i].mesh.empty();
        if (has) {
            empty_signs_.erase(keys[i]);
            blocks_.emplace(keys[i], std::move(meshes[i]));
        } else {
            empty_signs_[keys[i]] = meshes[i].signs;
        }
        if (had || has) dirty_chunks.insert(chunkOf(keys[i]));
    }
    remeshed_ = keys.size();
    extraction_ms_ = msSince(start);

    // Rebuild the changed chunks, move the window, commit.
    start = std::chrono::steady_clock::now();
    for (const BlockKey key : dirty_chunks) {
        auto it = chunks_.find(key);
        if (it == chunks_.end()) {
            Chunk c;
            if (free_ids_.empty()) {
                c.id = next_id_++;
            } else {
                c.id = free_ids_.back();
                free_ids_.pop_back();
            }
            c.centre = chunkCentre(key);
            it = chunks_.emplace(key, c).first;
        }
        if (!inWindow(it->second.centre) && !it->second.attached) continue;  // built on entering
        if (!rebuildChunk(key, it->second)) {
            free_ids_.push_back(it->second.id);
            chunks_.erase(it);
        }
    }
    for (auto it = chunks_.begin(); it != chunks_.end();) {
        Chunk& c = it->second;
        const bool in = inWindow(c.centre);
        if (in && !c.attached && !rebuildChunk(it->first, c)) {
            free_ids_.push_back(c.id);
            it = chunks_.erase(it);
            continue;
        }
        if (!in && c.attached) {
            scene_->removeBlock(c.id);
            c.attached = false;
        }
        ++it;
    }
    scene_->commit();
    commit_ms_ = msSince(start);
}

BlockKey BlockMeshMap::chunkOf(BlockKey block) const {
    const Eigen::Vector3i b = blockCoord(block);
    return blockKey(b.x() >> chunk_shift_, b.y() >> chunk_shift_, b.z() >> chunk_shift_);
}

bool BlockMeshMap::rebuildChunk(BlockKey chunk_key, Chunk& chunk) {
    const Eigen::Vector3i first = blockCoord(chunk_key) * (1 << chunk_shift_);
    const int n = 1 << chunk_shift_;
    TriangleMesh mesh;
    for (int x = 0; x < n; ++x) {
        for (int y = 0; y < n; ++y) {
            for (int z = 0; z < n; ++z) {
                const auto it = blocks_.find(blockKey(first.x() + x, first.y() + y, first.z() + z));
                if (it == blocks_.end()) continue;
                const TriangleMesh& m = it->second.mesh;
                const auto offset = static_cast<int>(mesh.vertices.size());
                mesh.vertices.insert(mesh.vertices.end(), m.vertices.begin(), m.vertices.end());
                for (const auto& t : m.triangles) {
                    mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
                }
            }
        }
    }
    if (mesh.empty()) {
        if (chunk.attached) scene_->removeBlock(chunk.id);
        chunk.attached = false;
        return false;
    }
    scene_->setBlock(chunk.id, mesh);
    chunk.attached = true;
    return true;
}

Eigen::Vector3d BlockMeshMap::chunkCentre(BlockKey chunk_key) const {
    const double size = maps_detail::kBlockSize << chunk_shift_;
    return (blockCoord(chunk_key).cast<double>() * size + Eigen::Vector3d::Constant(0.5 * size)) *
           config_.voxel_size;
}

bool BlockMeshMap::inWindow(const Eigen::Vector3d& chunk_centre) const {
    if (config_.target_range <= 0.0) return true;
    return (chunk_centre - origin_).squaredNorm() <= config_.target_range * config_.target_range;
}

void BlockMeshMap::finish() {
    if (pending_.empty()) return;
    std::vector<BlockKey> keys;
    for (const auto& [key, change] : pending_) keys.push_back(key);
    pending_.clear();
    update(keys);
    ++version_;
}

RegistrationTarget BlockMeshMap::target() const {
    RegistrationTarget t;
    t.version = version_;
    if (scene_ && scene_->numTriangles() > 0) t.ray_scene = scene_;
    return t;
}

std::size_t BlockMeshMap::memoryBytes() const {
    std::size_t total = 0;
    for (const auto& [name, bytes] : memoryParts()) total += bytes;
    return total;
}

std::vector<std::pair<std::string, std::size_t>> BlockMeshMap::memoryParts() const {
    std::size_t meshes = 0;
    for (const auto& [key, block] : blocks_) meshes += block.memoryBytes();
    return {{"tsdf_grid", volume_->distanceBytes()},
            {"weight_grid", volume_->weightBytes()},
            {"block_meshes", meshes}};
}

std::vector<std::pair<std::string, double>> BlockMeshMap::statistics() const {
    return {{"integration_ms", integration_ms_},
            {"extraction_ms", extraction_ms_},
            {"commit_ms", commit_ms_},
            {"blocks_remeshed", static_cast<double>(remeshed_)},
            {"blocks_pending", static_cast<double>(pending_.size())},
            {"blocks", static_cast<double>(blocks_.size())},
            {"scene_chunks", scene_ ? static_cast<double>(scene_->numBlocks()) : 0.0},
            {"scene_triangles", scene_ ? static_cast<double>(scene_->numTriangles()) : 0.0},
            {"mesh_latency_scans", 0.0}};
}

namespace {

// The blocks' meshes as one, their shared vertices (same edge key) welded; in key order.
TriangleMesh weld(std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> blocks) {
    std::sort(blocks.begin(), blocks.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    TriangleMesh out;
    std::unordered_map<std::uint64_t, int> vertex_of_edge;
    for (const auto& [key, block] : blocks) {
        std::vector<int> index(block->mesh.vertices.size());
        for (std::size_t v = 0; v < index.size(); ++v) {
            const auto [it, inserted] =
                vertex_of_edge.emplace(block->edge_keys[v], static_cast<int>(out.vertices.size()));
            if (inserted) out.vertices.push_back(block->mesh.vertices[v]);
            index[v] = it->second;
        }
        for (const auto& t : block->mesh.triangles) {
            out.triangles.emplace_back(index[t[0]], index[t[1]], index[t[2]]);
        }
    }
    out.removeUnreferencedVertices();
    out.computeTriangleNormals();
    out.computeVertexNormals();
    return out;
}

}  // namespace

std::optional<TriangleMesh> BlockMeshMap::mesh() const {
    std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> all;
    all.reserve(blocks_.size());
    for (const auto& [key, block] : blocks_) all.emplace_back(key, &block);
    return weld(std::move(all));
}

TriangleMesh BlockMeshMap::extractAll() const {
    const std::vector<BlockKey> keys = volume_->blockKeys();
    std::vector<maps_detail::BlockMesh> meshes(keys.size());
    constexpr int n = maps_detail::TsdfVolume::kBlockSamples + 6;
    float distance[n * n * n], weight[n * n * n];
    std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> all;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Eigen::Vector3i b = blockCoord(keys[i]);
        volume_->readBlock(b, margin(), distance, weight);
        meshes[i] = maps_detail::meshBlock(b, distance, weight, margin(), config_.voxel_size,
                                           config_.min_weight, config_.fill_holes);
        if (!meshes[i].mesh.empty()) all.emplace_back(keys[i], &meshes[i]);
    }
    return weld(std::move(all));
}

}  // namespace lidarmesh
