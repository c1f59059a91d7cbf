#include "maps/block_mesh_map.hpp"

#include <algorithm>
#include <chrono>
#include <unordered_set>

#include <tbb/parallel_for.h>

#include "maps/detail/block_mesher.hpp"
#include "maps/detail/tsdf_volume.hpp"
#include "raycast/embree_block_scene.hpp"

namespace lidarmesh {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct BlockMeshMap::Block {
    unsigned id = 0;              // geometry id in the scene
    Eigen::Vector3d centre;       // world frame
    maps_detail::BlockMesh mesh;  // never empty: a block without surface is dropped
    bool attached = false;        // in the scene
};

void BlockMeshMap::Config::validate(const ConfigNode& node) const {
    require(voxel_size > 0.0, node, "voxel_size", "> 0", voxel_size);
    require(truncation >= 1.0, node, "truncation", ">= 1 voxel", truncation);
    require(min_cosine > 0.0 && min_cosine <= 1.0, node, "min_cosine", "in (0, 1]", min_cosine);
    require(min_weight > 0.0, node, "min_weight", "> 0 (unobserved samples weigh 0)", min_weight);
    require(max_range >= 0.0, node, "max_range", ">= 0", max_range);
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
}

BlockMeshMap::~BlockMeshMap() = default;

void BlockMeshMap::integrate(const Scan& scan, const SE3& pose) {
    origin_ = pose * scan.origin;
    // Embree's float coordinates are relative to the first sensor position.
    if (!scene_) scene_ = std::make_shared<EmbreeBlockScene>(origin_);

    auto start = std::chrono::steady_clock::now();
    std::vector<Eigen::Vector3d> points, normals;
    points.reserve(scan.size());
    const bool with_normals = scan.hasNormals() && config_.min_cosine < 1.0;
    const double max2 = config_.max_range * config_.max_range;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const Eigen::Vector3d& p = scan.points[i];
        if (config_.max_range > 0.0 && (p - scan.origin).squaredNorm() > max2) continue;
        points.push_back(pose * p);
        if (with_normals) normals.push_back(pose.rotation() * scan.normals[i]);
    }
    std::unordered_set<maps_detail::BlockKey> changed;
    volume_->integrate(points, normals, origin_, changed);
    integration_ms_ = msSince(start);

    // Re-mesh the changed blocks, in parallel: each reads the field and writes its own mesh.
    start = std::chrono::steady_clock::now();
    std::vector<maps_detail::BlockKey> keys(changed.begin(), changed.end());
    std::sort(keys.begin(), keys.end());
    std::vector<maps_detail::BlockMesh> meshes(keys.size());
    arena_->execute([&] {
        tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
            constexpr int n = maps_detail::TsdfVolume::kBlockSamples;
            float distance[n * n * n], weight[n * n * n];
            const Eigen::Vector3i b = maps_detail::blockCoord(keys[i]);
            volume_->readBlock(b, distance, weight);
            meshes[i] =
                maps_detail::meshBlock(b, distance, weight, config_.voxel_size, config_.min_weight);
        });
    });
    remeshed_ = keys.size();
    extraction_ms_ = msSince(start);

    // Hand the changed blocks to the scene, move the window, commit.
    start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < keys.size(); ++i) updateBlock(keys[i], std::move(meshes[i]));
    for (auto& [key, block] : blocks_) {
        const bool in = inWindow(block);
        if (in != block.attached) setAttached(block, in);
    }
    scene_->commit();
    commit_ms_ = msSince(start);
    ++version_;
}

void BlockMeshMap::updateBlock(maps_detail::BlockKey key, maps_detail::BlockMesh&& mesh) {
    auto it = blocks_.find(key);
    if (mesh.mesh.empty()) {
        if (it == blocks_.end()) return;
        if (it->second.attached) scene_->removeBlock(it->second.id);
        free_ids_.push_back(it->second.id);
        blocks_.erase(it);
        return;
    }
    if (it == blocks_.end()) {
        Block b;
        if (free_ids_.empty()) {
            b.id = next_id_++;
        } else {
            b.id = free_ids_.back();
            free_ids_.pop_back();
        }
        const double half = 0.5 * maps_detail::kBlockSize;
        b.centre = (maps_detail::blockCoord(key).cast<double>() * maps_detail::kBlockSize +
                    Eigen::Vector3d::Constant(half)) *
                   config_.voxel_size;
        it = blocks_.emplace(key, std::move(b)).first;
    }
    Block& block = it->second;
    block.mesh = std::move(mesh);
    // A block in the scene is replaced now; one outside joins it if the window reaches it.
    if (block.attached) scene_->setBlock(block.id, block.mesh.mesh);
}

bool BlockMeshMap::inWindow(const Block& block) const {
    if (config_.target_range <= 0.0) return true;
    return (block.centre - origin_).squaredNorm() <= config_.target_range * config_.target_range;
}

void BlockMeshMap::setAttached(Block& block, bool attached) {
    if (attached) {
        scene_->setBlock(block.id, block.mesh.mesh);
    } else {
        scene_->removeBlock(block.id);
    }
    block.attached = attached;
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
    for (const auto& [key, block] : blocks_) meshes += block.mesh.memoryBytes();
    return {{"tsdf_grid", volume_->distanceBytes()},
            {"weight_grid", volume_->weightBytes()},
            {"block_meshes", meshes}};
}

std::vector<std::pair<std::string, double>> BlockMeshMap::statistics() const {
    return {{"integration_ms", integration_ms_},
            {"extraction_ms", extraction_ms_},
            {"commit_ms", commit_ms_},
            {"blocks_remeshed", static_cast<double>(remeshed_)},
            {"blocks", static_cast<double>(blocks_.size())},
            {"scene_blocks", scene_ ? static_cast<double>(scene_->numBlocks()) : 0.0},
            {"scene_triangles", scene_ ? static_cast<double>(scene_->numTriangles()) : 0.0},
            {"mesh_latency_scans", 0.0}};
}

namespace {

// The blocks' meshes as one, their shared vertices (same edge key) welded; in key order.
TriangleMesh weld(
    std::vector<std::pair<maps_detail::BlockKey, const maps_detail::BlockMesh*>> blocks) {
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
    std::vector<std::pair<maps_detail::BlockKey, const maps_detail::BlockMesh*>> all;
    all.reserve(blocks_.size());
    for (const auto& [key, block] : blocks_) all.emplace_back(key, &block.mesh);
    return weld(std::move(all));
}

TriangleMesh BlockMeshMap::extractAll() const {
    std::vector<maps_detail::BlockKey> keys = volume_->blockKeys();
    std::vector<maps_detail::BlockMesh> meshes(keys.size());
    constexpr int n = maps_detail::TsdfVolume::kBlockSamples;
    float distance[n * n * n], weight[n * n * n];
    std::vector<std::pair<maps_detail::BlockKey, const maps_detail::BlockMesh*>> all;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Eigen::Vector3i b = maps_detail::blockCoord(keys[i]);
        volume_->readBlock(b, distance, weight);
        meshes[i] =
            maps_detail::meshBlock(b, distance, weight, config_.voxel_size, config_.min_weight);
        if (!meshes[i].mesh.empty()) all.emplace_back(keys[i], &meshes[i]);
    }
    return weld(std::move(all));
}

}  // namespace lidarmesh
