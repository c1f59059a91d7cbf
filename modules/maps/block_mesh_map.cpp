#include "maps/block_mesh_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <unordered_set>

#include <tbb/parallel_for.h>

#include "core/free_heap.hpp"
#include "fusion/mesh_decimation.hpp"
#include "maps/detail/block_mesher.hpp"
#include "maps/detail/integration_points.hpp"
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

TriangleMesh weld(std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> blocks,
                  bool normals = true);

// Evicted blocks are looked for every this many scans: the TSDF's leaves are walked each time.
constexpr std::uint64_t kEvictEvery = 10;

}  // namespace

struct BlockMeshMap::SceneSlot {
    std::shared_ptr<EmbreeBlockScene> scene;
    std::unordered_map<BlockKey, unsigned> ids;  // chunk -> geometry id, chunks in the scene
    std::unordered_set<BlockKey> stale;          // chunks re-meshed since the scene was set
    std::vector<unsigned> free_ids;
    unsigned next_id = 0;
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
    require(mesh_max_error >= 0.0, node, "mesh_max_error", ">= 0 m (0 = off)", mesh_max_error);
    require(evict_distance >= 0.0, node, "evict_distance", ">= 0 m (0 = off)", evict_distance);
    if (evict_distance > 0.0) {
        // Nothing a ray can still change or is cast on may leave, nor a neighbour of such a
        // block (its re-meshing reads their shared samples): eviction goes by chunk centre, so
        // two chunk diagonals of margin.
        const double chunk = maps_detail::kBlockSize * scene_chunk * voxel_size;
        const double reach = std::max(max_range, target_range) + truncation * voxel_size +
                             2.0 * std::sqrt(3.0) * chunk;
        if (max_range <= 0.0 || target_range <= 0.0 || evict_distance <= reach) {
            node["evict_distance"].fail(
                "evicts blocks a scan can still change or cast rays on; use max_range > 0, "
                "target_range > 0 and evict_distance > max(max_range, target_range) + "
                "truncation + two scene chunk diagonals (" +
                std::to_string(reach) + " m here)");
        }
        if (mesh_max_error > 0.0) {
            node["mesh_max_error"].fail(
                "decimates the whole mesh at the end, but with evict_distance the mesh is kept "
                "as tiles; use global_mesh.max_error instead");
        }
    }
}

BlockMeshMap::BlockMeshMap(const Config& config)
    : config_(config), tiles_(config.global_mesh.tile) {
    maps_detail::TsdfParams p;
    p.voxel_size = config.voxel_size;
    p.truncation = config.truncation * config.voxel_size;
    p.linear_weighting = config.weighting == "linear";
    p.min_cosine = config.min_cosine;
    volume_ = std::make_unique<maps_detail::TsdfVolume>(p);
    rays_ = std::make_unique<maps_detail::IntegrationPoints>();
    arena_ = config.threads > 0 ? std::make_unique<tbb::task_arena>(config.threads)
                                : std::make_unique<tbb::task_arena>();
    chunk_shift_ = 0;
    while ((1 << chunk_shift_) < config.scene_chunk) ++chunk_shift_;
    slots_.push_back(std::make_unique<SceneSlot>());
    if (config.async) slots_.push_back(std::make_unique<SceneSlot>());
}

BlockMeshMap::~BlockMeshMap() {
    // The update and the tile work in flight work on the members: let them end first.
    if (running_.valid()) running_.wait();
    if (tile_work_.valid()) tile_work_.wait();
}

void BlockMeshMap::integrate(const Scan& scan, const SE3& pose) {
    // Embree's float coordinates are relative to the first sensor position.
    if (!slots_[0]->scene) {
        for (auto& slot : slots_)
            slot->scene = std::make_shared<EmbreeBlockScene>(pose * scan.origin);
    }
    if (!config_.async) {
        integrateNow(scan, pose, *slots_[0]);
        report_ = std::move(next_report_);
        ++version_;
        return;
    }
    join();
    SceneSlot& back = *slots_[1 - front_];
    running_ = std::async(std::launch::async,
                          [this, scan, pose, &back] { integrateNow(scan, pose, back); });
}

void BlockMeshMap::join() {
    if (!running_.valid()) return;
    running_.get();
    front_ = 1 - front_;
    report_ = std::move(next_report_);
    ++version_;
}

void BlockMeshMap::integrateNow(const Scan& scan, const SE3& pose, SceneSlot& slot) {
    origin_ = pose * scan.origin;
    auto start = std::chrono::steady_clock::now();
    rays_->select(scan, pose, config_.max_range, config_.integration_voxel,
                  config_.min_cosine < 1.0);
    maps_detail::TsdfVolume::BlockChanges changed;
    arena_->execute(
        [&] { volume_->integrate(rays_->points(), rays_->normals(), origin_, margin(), changed); });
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
    UpdateReport& r = next_report_;
    r.integration_ms = msSince(start);

    start = std::chrono::steady_clock::now();
    remesh(due);
    r.extraction_ms = msSince(start);
    start = std::chrono::steady_clock::now();
    syncScene(slot);
    r.commit_ms = msSince(start);
    r.remeshed = due.size();
    if (config_.evict_distance > 0.0 && ++integrated_ % kEvictEvery == 0) {
        evictFarBlocks(config_.evict_distance);
    }
    report(slot);
}

void BlockMeshMap::evictFarBlocks(double distance) {
    const double d2 = distance * distance;
    std::vector<BlockKey> keys;
    for (const BlockKey key : volume_->blockKeys()) {
        if ((chunkCentre(chunkOf(key)) - origin_).squaredNorm() > d2) {
            keys.push_back(key);
        }
    }
    evictLeaving(keys, {origin_}, config_.global_mesh.final_distance);
}

void BlockMeshMap::evictLeaving(const std::vector<BlockKey>& keys,
                                std::vector<Eigen::Vector3d> positions, double final_distance) {
    // Pending changes first: what leaves is the surface of the TSDF as it is now. So are the
    // pending blocks whose cells read an evicted block's samples (a block reads its +x, +y, +z
    // neighbours' and `margin` more each way): they can no longer change, but a block due
    // outside the ray-cast window waits for finish(), when those samples would be gone.
    const std::unordered_set<BlockKey> leaving(keys.begin(), keys.end());
    const int m = margin();
    std::vector<BlockKey> due;
    for (const auto& [key, change] : pending_) {
        const Eigen::Vector3i b = blockCoord(key);
        bool reads_leaving = leaving.count(key) > 0;
        for (int dx = -m; dx <= 1 + m && !reads_leaving; ++dx) {
            for (int dy = -m; dy <= 1 + m && !reads_leaving; ++dy) {
                for (int dz = -m; dz <= 1 + m && !reads_leaving; ++dz) {
                    reads_leaving = leaving.count(blockKey(b.x() + dx, b.y() + dy, b.z() + dz));
                }
            }
        }
        if (reads_leaving) due.push_back(key);
    }
    for (const BlockKey key : due) pending_.erase(key);
    remesh(due);
    evictBlocks(keys, std::move(positions), final_distance);
}

Scan BlockMeshMap::keyframeScan(const Scan& scan) const {
    maps_detail::IntegrationPoints rays;
    rays.select(scan, SE3::identity(), config_.max_range, config_.integration_voxel,
                config_.min_cosine < 1.0);
    Scan out;
    out.points = rays.points();
    out.normals = rays.normals();
    out.origin = scan.origin;
    return out;
}

void BlockMeshMap::rebuildSurface(const std::vector<SE3>& poses,
                                  const std::function<Scan(std::size_t)>& scan_of) {
    rebuilding_ = true;
    // The last keyframe that comes near each 8 m column (x-y), within evict_distance of any
    // point of it: a block whose chunk centre lies in a column no later keyframe comes near
    // can leave.
    constexpr double kCell = 8.0;
    constexpr std::int64_t kBias = 1 << 30;
    auto cellOf = [](const Eigen::Vector3d& p) {
        return std::pair<std::int64_t, std::int64_t>(
            static_cast<std::int64_t>(std::floor(p.x() / kCell)),
            static_cast<std::int64_t>(std::floor(p.y() / kCell)));
    };
    auto cellKey = [](std::int64_t x, std::int64_t y) {
        return (static_cast<std::uint64_t>(x + kBias) << 32) |
               static_cast<std::uint64_t>((y + kBias) & 0xffffffff);
    };
    const bool evict = config_.evict_distance > 0.0;
    std::unordered_map<std::uint64_t, std::size_t> last_near;
    if (evict) {
        const double reach = config_.evict_distance + kCell * std::sqrt(0.5);
        const auto r = static_cast<std::int64_t>(std::ceil(reach / kCell)) + 1;
        for (std::size_t k = 0; k < poses.size(); ++k) {
            const Eigen::Vector3d p = poses[k].translation();
            const auto [cx, cy] = cellOf(p);
            for (std::int64_t x = cx - r; x <= cx + r; ++x) {
                for (std::int64_t y = cy - r; y <= cy + r; ++y) {
                    const double dx = (static_cast<double>(x) + 0.5) * kCell - p.x();
                    const double dy = (static_cast<double>(y) + 0.5) * kCell - p.y();
                    if (std::hypot(dx, dy) <= reach) last_near[cellKey(x, y)] = k;
                }
            }
        }
    }
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const Scan scan = scan_of(k);
        origin_ = poses[k] * scan.origin;
        // The keyframe's rays are already selected (keyframeScan): each is cast as it is.
        rays_->select(scan, poses[k], 0.0, 0.0, config_.min_cosine < 1.0);
        maps_detail::TsdfVolume::BlockChanges changed;
        arena_->execute([&] {
            volume_->integrate(rays_->points(), rays_->normals(), origin_, margin(), changed);
        });
        for (const auto& [key, c] : changed) pending_[key] = kDue;
        if (!evict || (k + 1) % kEvictEvery != 0 || k + 1 == poses.size()) continue;
        std::vector<BlockKey> keys;
        for (const BlockKey key : volume_->blockKeys()) {
            const auto [x, y] = cellOf(chunkCentre(chunkOf(key)));
            const auto it = last_near.find(cellKey(x, y));
            if (it == last_near.end() || it->second <= k) keys.push_back(key);
        }
        // Tiles become final once no later keyframe comes within final_distance.
        std::vector<Eigen::Vector3d> later;
        for (std::size_t j = k + 1; j < poses.size(); ++j) later.push_back(poses[j].translation());
        evictLeaving(keys, std::move(later), config_.global_mesh.final_distance);
        releaseFreeHeap();
    }
    integrated_ += poses.size();
}

void BlockMeshMap::evictBlocks(const std::vector<BlockKey>& keys,
                               std::vector<Eigen::Vector3d> positions, double final_distance) {
    std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> meshes;
    for (const BlockKey key : keys) {
        const auto it = blocks_.find(key);
        if (it != blocks_.end()) meshes.emplace_back(key, &it->second);
    }
    // Welded on their shared edges; joined to the tiles by position in the background. No
    // normals: tiles do not keep them (at the end of a 40-frame city run, 33 MB of the peak).
    TriangleMesh evicted = meshes.empty() ? TriangleMesh() : weld(std::move(meshes), false);
    for (const BlockKey key : keys) {
        empty_signs_.erase(key);
        if (blocks_.erase(key) == 0) continue;
        const auto it = chunk_blocks_.find(chunkOf(key));
        if (it != chunk_blocks_.end() && --it->second == 0) chunk_blocks_.erase(it);
    }
    volume_->removeBlocks(keys);
    evicted_ += keys.size();
    // One batch at a time, in order: the tiles do not depend on the timing.
    waitForTiles();
    tile_work_ = std::async(
        std::launch::async,
        [this, mesh = std::move(evicted), positions = std::move(positions),
         final_distance]() mutable { addToTiles(std::move(mesh), positions, final_distance); });
}

void BlockMeshMap::addToTiles(TriangleMesh evicted, const std::vector<Eigen::Vector3d>& positions,
                              double final_distance) {
    if (!evicted.empty()) {
        // To the tiles around them by position: a vertex on an edge two blocks share is
        // computed from the same samples, so it is bit-identical in both.
        for (auto& v : evicted.vertices) v = maps_detail::MeshTiles::snapped(v);
        Eigen::Vector3d lo = evicted.vertices.front(), hi = lo;
        for (const auto& v : evicted.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        TriangleMesh near = tiles_.take(lo, hi);
        near.append(evicted);
        tiles_.put(weldVertices(near));
    }
    const GlobalMeshConfig& g = config_.global_mesh;
    if (final_distance > 0.0) tiles_.finalizeFarFrom(positions, final_distance, g.max_error);
    const maps_detail::MeshTiles::Sizes sizes = tiles_.sizes();
    std::lock_guard<std::mutex> lock(tiles_mutex_);
    tile_sizes_ = sizes;
}

void BlockMeshMap::waitForTiles() const {
    if (tile_work_.valid()) tile_work_.get();
}

void BlockMeshMap::remesh(const std::vector<BlockKey>& keys_in) {
    std::vector<BlockKey> keys = keys_in;
    std::sort(keys.begin(), keys.end());
    // In batches, each replacing its blocks before the next is meshed: a scan re-meshes most
    // blocks in view, and old and new meshes of all of them at once were a third of the
    // blocks' memory on top of the map.
    constexpr std::size_t kBatch = 1024;
    std::vector<maps_detail::BlockMesh> meshes;
    for (std::size_t first = 0; first < keys.size(); first += kBatch) {
        const std::size_t count = std::min(kBatch, keys.size() - first);
        meshes.assign(count, {});
        // In parallel: each block reads the field and writes its own mesh.
        arena_->execute([&] {
            tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
                constexpr int n = maps_detail::TsdfVolume::kBlockSamples + 6;
                float distance[n * n * n], weight[n * n * n];
                const Eigen::Vector3i b = blockCoord(keys[first + i]);
                volume_->readBlock(b, margin(), distance, weight);
                meshes[i] =
                    maps_detail::meshBlock(b, distance, weight, margin(), config_.voxel_size,
                                           config_.min_weight, config_.fill_holes);
            });
        });
        for (std::size_t i = 0; i < count; ++i) replaceBlock(keys[first + i], std::move(meshes[i]));
    }
}

void BlockMeshMap::replaceBlock(BlockKey key, maps_detail::BlockMesh mesh) {
    const bool had = blocks_.erase(key) > 0;
    const bool has = !mesh.mesh.empty();
    if (has) {
        empty_signs_.erase(key);
        blocks_.emplace(key, std::move(mesh));
    } else {
        empty_signs_[key] = mesh.signs;
    }
    if (!had && !has) return;
    const BlockKey chunk = chunkOf(key);
    if (has != had) {
        int& count = chunk_blocks_[chunk];
        count += has ? 1 : -1;
        if (count == 0) chunk_blocks_.erase(chunk);
    }
    if (rebuilding_) return;  // no scene to bring up to date
    for (auto& slot : slots_) slot->stale.insert(chunk);
}

void BlockMeshMap::syncScene(SceneSlot& slot) {
    EmbreeBlockScene& scene = *slot.scene;
    // Out: the chunks that left the window or lost their surface.
    for (auto it = slot.ids.begin(); it != slot.ids.end();) {
        if (chunk_blocks_.count(it->first) == 0 || !inWindow(chunkCentre(it->first))) {
            scene.removeBlock(it->second);
            slot.free_ids.push_back(it->second);
            it = slot.ids.erase(it);
        } else {
            ++it;
        }
    }
    // In: the window's chunks new to this scene or re-meshed since it was last set, their
    // meshes assembled in parallel.
    std::vector<std::pair<unsigned, BlockKey>> changed;
    for (const auto& [chunk, count] : chunk_blocks_) {
        if (!inWindow(chunkCentre(chunk))) continue;
        auto it = slot.ids.find(chunk);
        if (it != slot.ids.end() && slot.stale.count(chunk) == 0) continue;
        if (it == slot.ids.end()) {
            unsigned id = slot.next_id;
            if (slot.free_ids.empty()) {
                ++slot.next_id;
            } else {
                id = slot.free_ids.back();
                slot.free_ids.pop_back();
            }
            it = slot.ids.emplace(chunk, id).first;
        }
        changed.emplace_back(it->second, chunk);
    }
    // In id order, so that the scene's changes do not depend on the hash tables' order; in
    // batches, so that only a batch's chunk meshes exist at once besides the scene's copies.
    std::sort(changed.begin(), changed.end());
    constexpr std::size_t kBatch = 128;
    std::vector<TriangleMesh> meshes;
    std::vector<std::pair<unsigned, const TriangleMesh*>> blocks;
    for (std::size_t first = 0; first < changed.size(); first += kBatch) {
        const std::size_t count = std::min(kBatch, changed.size() - first);
        meshes.assign(count, {});
        blocks.resize(count);
        arena_->execute([&] {
            tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
                meshes[i] = chunkMesh(changed[first + i].second);
                blocks[i] = {changed[first + i].first, &meshes[i]};
            });
            scene.setBlocks(blocks);
        });
    }
    slot.stale.clear();
    scene.commit();
}

TriangleMesh BlockMeshMap::chunkMesh(BlockKey chunk_key) const {
    const Eigen::Vector3i first = blockCoord(chunk_key) * (1 << chunk_shift_);
    const int n = 1 << chunk_shift_;
    std::vector<const TriangleMesh*> parts;
    std::size_t vertices = 0, triangles = 0;
    for (int x = 0; x < n; ++x) {
        for (int y = 0; y < n; ++y) {
            for (int z = 0; z < n; ++z) {
                const auto it = blocks_.find(blockKey(first.x() + x, first.y() + y, first.z() + z));
                if (it == blocks_.end()) continue;
                parts.push_back(&it->second.mesh);
                vertices += it->second.mesh.vertices.size();
                triangles += it->second.mesh.triangles.size();
            }
        }
    }
    const bool normals = config_.hit_normals == "interpolated";
    TriangleMesh mesh;
    mesh.vertices.reserve(vertices);
    if (normals) mesh.vertex_normals.reserve(vertices);
    mesh.triangles.reserve(triangles);
    for (const TriangleMesh* m : parts) {
        const std::size_t first_vertex = mesh.vertices.size();
        const std::size_t first_triangle = mesh.triangles.size();
        const auto offset = static_cast<int>(first_vertex);
        mesh.vertices.insert(mesh.vertices.end(), m->vertices.begin(), m->vertices.end());
        for (const auto& t : m->triangles) {
            mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
        }
        // Each block's own vertex normals, computed here rather than kept with the block:
        // only the scene reads them.
        if (normals) mesh.computeVertexNormals(first_vertex, first_triangle);
    }
    return mesh;
}

void BlockMeshMap::report(const SceneSlot& slot) {
    UpdateReport& r = next_report_;
    r.pending = pending_.size();
    r.blocks = blocks_.size();
    r.chunks = slot.scene ? slot.scene->numBlocks() : 0;  // none while rebuilding
    r.triangles = slot.scene ? slot.scene->numTriangles() : 0;
    std::size_t meshes = 0;
    for (const auto& [key, block] : blocks_) meshes += block.memoryBytes();
    r.evicted = evicted_;
    {
        std::lock_guard<std::mutex> lock(tiles_mutex_);
        r.tiles = tile_sizes_;
    }
    r.memory = {{"tsdf_grid", volume_->gridBytes()},
                {"block_meshes", meshes},
                {"global_mesh", r.tiles.memory_geometry},
                {"global_mesh_attributes", r.tiles.memory_attributes}};
}

BlockKey BlockMeshMap::chunkOf(BlockKey block) const {
    const Eigen::Vector3i b = blockCoord(block);
    return blockKey(b.x() >> chunk_shift_, b.y() >> chunk_shift_, b.z() >> chunk_shift_);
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
    join();
    // With eviction the scenes go first, before the pending blocks are re-meshed and evicted:
    // no ray is cast any more, and both would otherwise add to their memory (Embree's BVHs
    // were 93 MB of the end-of-run peak on a 40-frame city run).
    if (config_.evict_distance > 0.0) releaseScenes();
    if (pending_.empty()) {
        evictAll();
        return;
    }
    std::vector<BlockKey> keys;
    for (const auto& [key, change] : pending_) keys.push_back(key);
    pending_.clear();
    auto start = std::chrono::steady_clock::now();
    remesh(keys);
    next_report_.integration_ms = 0.0;
    next_report_.extraction_ms = msSince(start);
    start = std::chrono::steady_clock::now();
    // With eviction the scenes are gone (above): nothing to bring up to date.
    if (config_.evict_distance <= 0.0 && !rebuilding_) syncScene(*slots_[front_]);
    next_report_.commit_ms = msSince(start);
    next_report_.remeshed = keys.size();
    report(*slots_[front_]);
    report_ = std::move(next_report_);
    ++version_;
    evictAll();
}

void BlockMeshMap::releaseScenes() {
    for (auto& slot : slots_) {
        if (!slot->scene) continue;  // nothing integrated yet
        for (const auto& [chunk, id] : slot->ids) slot->scene->removeBlock(id);
        slot->ids.clear();
        slot->free_ids.clear();
        slot->stale.clear();
        slot->next_id = 0;
        slot->scene->commit();
    }
    releaseFreeHeap();
}

void BlockMeshMap::evictAll() {
    // The drive is over: every block joins the tiles, and every tile is final.
    if (config_.evict_distance <= 0.0) return;
    // The blocks a group of 2 x 2 tile columns at a time, in group order, rather than the
    // window's mesh welded at once (that was 180-540 MB over the largest per-frame RSS of a
    // city run). A group's blocks reach its own tiles and their neighbours' (cut vertices),
    // which are taken back and welded with them, so after each group the tiles farther than
    // a tile from every column still to come are final. Groups, not single columns: each
    // batch takes back the tiles around it, and column by column every tile was taken and
    // welded about nine times (a fifth of a 150-frame city run's finish).
    constexpr int kGroup = 2;
    const double tile = config_.global_mesh.tile;
    const double block = maps_detail::kBlockSize * config_.voxel_size;
    std::map<std::pair<long, long>, std::vector<BlockKey>> groups;
    for (const BlockKey key : volume_->blockKeys()) {
        const Eigen::Vector3d centre =
            (blockCoord(key).cast<double>() + Eigen::Vector3d::Constant(0.5)) * block;
        groups[{static_cast<long>(std::floor(centre.x() / (kGroup * tile))),
                static_cast<long>(std::floor(centre.y() / (kGroup * tile)))}]
            .push_back(key);
    }
    while (!groups.empty()) {
        const auto first = groups.begin();
        std::vector<BlockKey> keys = std::move(first->second);
        groups.erase(first);
        std::vector<Eigen::Vector3d> later;
        for (const auto& [group, group_keys] : groups) {
            for (int i = 0; i < kGroup * kGroup; ++i) {
                later.emplace_back(
                    (static_cast<double>(group.first * kGroup + i % kGroup) + 0.5) * tile,
                    (static_cast<double>(group.second * kGroup + i / kGroup) + 0.5) * tile, 0.0);
            }
        }
        evictBlocks(keys, later, config_.global_mesh.final_distance > 0.0 ? tile : 0.0);
        releaseFreeHeap();
    }
    waitForTiles();
    report(*slots_[front_]);
    report_.memory = next_report_.memory;
    report_.evicted = next_report_.evicted;
    report_.tiles = next_report_.tiles;
}

RegistrationTarget BlockMeshMap::target() const {
    RegistrationTarget t;
    t.version = version_;
    const auto& scene = slots_[front_]->scene;
    if (scene && scene->numTriangles() > 0) t.ray_scene = scene;
    return t;
}

std::size_t BlockMeshMap::memoryBytes() const {
    std::size_t total = 0;
    for (const auto& [name, bytes] : memoryParts()) total += bytes;
    return total;
}

std::vector<std::pair<std::string, std::size_t>> BlockMeshMap::memoryParts() const {
    if (!report_.memory.empty()) return report_.memory;
    return {
        {"tsdf_grid", 0}, {"block_meshes", 0}, {"global_mesh", 0}, {"global_mesh_attributes", 0}};
}

std::vector<std::pair<std::string, double>> BlockMeshMap::statistics() const {
    const UpdateReport& r = report_;
    return {{"integration_ms", r.integration_ms},
            {"extraction_ms", r.extraction_ms},
            {"commit_ms", r.commit_ms},
            {"blocks_remeshed", static_cast<double>(r.remeshed)},
            {"blocks_pending", static_cast<double>(r.pending)},
            {"blocks", static_cast<double>(r.blocks)},
            {"scene_chunks", static_cast<double>(r.chunks)},
            {"scene_triangles", static_cast<double>(r.triangles)},
            {"mesh_latency_scans", running_.valid() ? 1.0 : 0.0},
            {"evicted_blocks", static_cast<double>(r.evicted)},
            {"global_tiles", static_cast<double>(r.tiles.tiles)},
            {"global_tiles_spilled", static_cast<double>(r.tiles.spilled_tiles)},
            {"global_mesh_bytes",
             static_cast<double>(r.tiles.memory_geometry + r.tiles.memory_attributes +
                                 r.tiles.spilled_bytes)}};
}

namespace {

// The blocks' meshes as one, their shared vertices (same edge key) welded; in key order.
TriangleMesh weld(std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> blocks,
                  bool normals) {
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
    if (normals) {
        out.computeTriangleNormals();
        out.computeVertexNormals();
    }
    return out;
}

}  // namespace

std::optional<TriangleMesh> BlockMeshMap::mesh() const {
    if (running_.valid()) running_.wait();
    std::vector<std::pair<BlockKey, const maps_detail::BlockMesh*>> all;
    all.reserve(blocks_.size());
    for (const auto& [key, block] : blocks_) all.emplace_back(key, &block);
    TriangleMesh welded = weld(std::move(all));
    if (config_.evict_distance > 0.0) {
        waitForTiles();
        // The evicted tiles and the blocks still in the TSDF, welded where they meet.
        for (auto& v : welded.vertices) v = maps_detail::MeshTiles::snapped(v);
        TriangleMesh joined = tiles_.joined();
        welded.vertex_normals.clear();
        welded.triangle_normals.clear();
        joined.append(welded);
        joined = weldVertices(joined);
        joined.computeTriangleNormals();
        joined.computeVertexNormals();
        return joined;
    }
    if (config_.mesh_max_error <= 0.0) return welded;
    MeshDecimationConfig decimation;
    decimation.max_error = config_.mesh_max_error;
    return decimateMesh(welded, decimation);
}

bool BlockMeshMap::writeMesh(const std::string& path) const {
    if (running_.valid()) running_.wait();
    if (config_.evict_distance > 0.0 && blocks_.empty()) {
        waitForTiles();
        if (tiles_.sizes().triangles == 0) return false;
        tiles_.writePly(path);
        return true;
    }
    return Map::writeMesh(path);
}

void BlockMeshMap::setTileFolder(const std::string& folder) {
    const GlobalMeshConfig& g = config_.global_mesh;
    if (config_.evict_distance > 0.0 && g.spill && g.final_distance > 0.0) {
        tiles_.spillTo(folder);
    }
}

TriangleMesh BlockMeshMap::extractAll() const {
    if (running_.valid()) running_.wait();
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
