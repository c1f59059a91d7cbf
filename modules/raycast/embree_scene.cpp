#include "raycast/embree_scene.hpp"

#include <algorithm>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include "raycast/detail/ray_stream.hpp"
#include "raycast/embree_device.hpp"

namespace lidarmesh {

namespace {

Eigen::Vector3d boundingBoxCentre(const std::vector<Eigen::Vector3d>& vertices) {
    if (vertices.empty()) return Eigen::Vector3d::Zero();
    Eigen::Vector3d lo = vertices.front(), hi = vertices.front();
    for (const auto& v : vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return 0.5 * (lo + hi);
}

}  // namespace

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;  // null for an empty mesh
    // Subtracted from vertices and ray origins before they are converted to float.
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    // Each hit's distance is recomputed exactly from its triangle's plane.
    raycast_detail::HitSurface surface;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

EmbreeScene::EmbreeScene(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
    mesh.validate("EmbreeScene mesh");
    Impl& s = *impl_;
    const std::size_t n = mesh.triangles.size();
    if (n == 0) return;

    s.device = raycast_detail::retainSharedDevice();
    s.offset = boundingBoxCentre(mesh.vertices);

    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.vertices.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    raycast_detail::throwOnDeviceError(s.device, "allocating the mesh buffers");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3f v = (mesh.vertices[i] - s.offset).cast<float>();
        std::copy(v.data(), v.data() + 3, vertices + 3 * i);
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k)
            indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
    }
    // The index buffer lives as long as the geometry, which the scene keeps.
    s.surface.assign(mesh, indices, /*interpolate=*/false);
    rtcCommitGeometry(geometry);

    s.scene = rtcNewScene(s.device);
    // Robust mode keeps the triangle test watertight: no ray slips between two triangles that
    // share an edge (a LiDAR would otherwise see through the road).
    rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_MEDIUM);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(s.scene);
    raycast_detail::throwOnDeviceError(s.device, "building the BVH");
}

EmbreeScene::~EmbreeScene() = default;
EmbreeScene::EmbreeScene(EmbreeScene&&) noexcept = default;
EmbreeScene& EmbreeScene::operator=(EmbreeScene&&) noexcept = default;

std::size_t EmbreeScene::numTriangles() const { return impl_ ? impl_->surface.size() : 0; }

void EmbreeScene::intersect(const std::vector<Eigen::Vector3d>& origins,
                            const std::vector<Eigen::Vector3d>& directions, double t_near,
                            double t_far, std::vector<RayHit>& hits) const {
    const RTCScene scene = impl_ ? impl_->scene : nullptr;
    const Eigen::Vector3d offset = impl_ ? impl_->offset : Eigen::Vector3d::Zero();
    raycast_detail::castRays(
        scene, offset, origins, directions, t_near, t_far, hits,
        [this](unsigned) -> const raycast_detail::HitSurface& { return impl_->surface; });
}

}  // namespace lidarmesh
