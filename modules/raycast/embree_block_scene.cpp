#include "raycast/embree_block_scene.hpp"

#include <algorithm>
#include <vector>

#include <tbb/parallel_for.h>

#include <embree3/rtcore.h>

#include "raycast/detail/ray_stream.hpp"
#include "raycast/embree_device.hpp"

namespace lidarmesh {

struct EmbreeBlockScene::Impl {
    struct Block {
        RTCGeometry geometry = nullptr;  // null: no such block
        raycast_detail::HitSurface surface;
    };
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    Eigen::Vector3d offset;
    std::vector<Block> blocks;  // by id
    std::size_t triangles = 0;
    std::size_t live = 0;
    std::size_t pending = 0;

    ~Impl() {
        for (Block& b : blocks) {
            if (b.geometry) rtcReleaseGeometry(b.geometry);
        }
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

EmbreeBlockScene::EmbreeBlockScene(const Eigen::Vector3d& offset)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.offset = offset;
    s.device = raycast_detail::retainSharedDevice();
    s.scene = rtcNewScene(s.device);
    // DYNAMIC: a two-level build, where a commit rebuilds only the modified geometries' BVHs;
    // ROBUST: watertight triangle tests, so no ray slips between two blocks' shared edges;
    // COMPACT: Embree's compact BVH layout (no memory-hungry leaf layouts or builders). On
    // realtime.yaml's city run it cuts peak RSS by 62 MB (692 -> 630) for 2 ms more
    // registration a frame (15.4 -> 17.6 ms median, same hits; modules/maps/README.md, "The
    // incremental block mesh").
    rtcSetSceneFlags(s.scene,
                     RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT);
    rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_LOW);
    rtcCommitScene(s.scene);
    raycast_detail::throwOnDeviceError(s.device, "creating the block scene");
}

EmbreeBlockScene::~EmbreeBlockScene() = default;

void EmbreeBlockScene::setBlock(unsigned id, const TriangleMesh& mesh) { setBlocks({{id, &mesh}}); }

void EmbreeBlockScene::setBlocks(
    const std::vector<std::pair<unsigned, const TriangleMesh*>>& blocks) {
    Impl& s = *impl_;
    // Serially, what touches the scene: geometries attached, buffers allocated.
    struct Fill {
        const TriangleMesh* mesh;
        unsigned id;  // not a pointer into s.blocks: it may grow while the fills are listed
        float* vertices;
        unsigned* indices;
    };
    std::vector<Fill> fills;
    fills.reserve(blocks.size());
    for (const auto& [id, mesh] : blocks) {
        if (mesh->triangles.empty()) {
            removeBlock(id);
            continue;
        }
        if (id >= s.blocks.size()) s.blocks.resize(id + 1);
        Impl::Block& b = s.blocks[id];
        if (!b.geometry) {
            b.geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
            rtcSetGeometryBuildQuality(b.geometry, RTC_BUILD_QUALITY_LOW);
            rtcAttachGeometryByID(s.scene, b.geometry, id);
            ++s.live;
        } else {
            s.triangles -= b.surface.size();
        }
        // New buffers on the attached geometry: Embree rebuilds its BVH at the next commit.
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(b.geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), mesh->vertices.size()));
        auto* indices = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(b.geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh->triangles.size()));
        raycast_detail::throwOnDeviceError(s.device, "allocating a block's buffers");
        fills.push_back({mesh, id, vertices, indices});
    }
    // In parallel, each block's own memory: its buffers and hit surface.
    tbb::parallel_for(std::size_t{0}, fills.size(), [&](std::size_t f) {
        const Fill& fill = fills[f];
        const TriangleMesh& mesh = *fill.mesh;
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Eigen::Vector3f v = (mesh.vertices[i] - s.offset).cast<float>();
            std::copy(v.data(), v.data() + 3, fill.vertices + 3 * i);
        }
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            for (int k = 0; k < 3; ++k)
                fill.indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
        }
        s.blocks[fill.id].surface.assign(mesh, fill.indices, /*interpolate=*/true);
    });
    for (const Fill& fill : fills) {
        rtcCommitGeometry(s.blocks[fill.id].geometry);
        s.triangles += s.blocks[fill.id].surface.size();
        ++s.pending;
    }
}

void EmbreeBlockScene::removeBlock(unsigned id) {
    Impl& s = *impl_;
    if (!contains(id)) return;
    Impl::Block& b = s.blocks[id];
    rtcDetachGeometry(s.scene, id);
    rtcReleaseGeometry(b.geometry);
    b.geometry = nullptr;
    s.triangles -= b.surface.size();
    b.surface = {};
    --s.live;
    ++s.pending;
}

bool EmbreeBlockScene::contains(unsigned id) const {
    return id < impl_->blocks.size() && impl_->blocks[id].geometry != nullptr;
}

void EmbreeBlockScene::commit() {
    Impl& s = *impl_;
    if (s.pending == 0) return;
    rtcCommitScene(s.scene);
    raycast_detail::throwOnDeviceError(s.device, "committing the block scene");
    s.pending = 0;
}

void EmbreeBlockScene::intersect(const std::vector<Eigen::Vector3d>& origins,
                                 const std::vector<Eigen::Vector3d>& directions, double t_near,
                                 double t_far, std::vector<RayHit>& hits) const {
    const Impl& s = *impl_;
    raycast_detail::castRays(
        s.live > 0 ? s.scene : nullptr, s.offset, origins, directions, t_near, t_far, hits,
        [&s](unsigned id) -> const raycast_detail::HitSurface& { return s.blocks[id].surface; });
}

std::size_t EmbreeBlockScene::numTriangles() const { return impl_->triangles; }
std::size_t EmbreeBlockScene::numBlocks() const { return impl_->live; }
std::size_t EmbreeBlockScene::pendingBlocks() const { return impl_->pending; }

}  // namespace lidarmesh
