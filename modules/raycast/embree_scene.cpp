#include "raycast/embree_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "raycast/embree_device.hpp"

namespace lidarmesh {

namespace {

// Rays per rtcIntersect1M call: large enough for Embree to sort the stream into packets,
// small enough to live on the stack.
constexpr std::size_t kStreamSize = 256;
// Rays per TBB task.
constexpr std::size_t kTaskSize = 4 * kStreamSize;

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
    // Per triangle, in double: the unit normal n (as wound) and n . v0, the plane of the
    // triangle, from which each hit's distance is recomputed exactly.
    std::vector<Eigen::Vector3d> normals;
    std::vector<double> plane_offsets;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }

    void castStream(const Eigen::Vector3d* origins, bool shared_origin,
                    const Eigen::Vector3d* directions, std::size_t count, float t_near, float t_far,
                    RayHit* hits) const;
    double refineDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          int triangle, float embree_t, double t_near, double t_far) const;
};

EmbreeScene::EmbreeScene(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
    mesh.validate("EmbreeScene mesh");
    Impl& s = *impl_;
    const std::size_t n = mesh.triangles.size();
    s.normals.resize(n);
    s.plane_offsets.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& tri = mesh.triangles[i];
        const Eigen::Vector3d& v0 = mesh.vertices[tri[0]];
        const Eigen::Vector3d c = (mesh.vertices[tri[1]] - v0).cross(mesh.vertices[tri[2]] - v0);
        const double len = c.norm();
        s.normals[i] = len > 0.0 ? Eigen::Vector3d(c / len) : Eigen::Vector3d::Zero();
        s.plane_offsets[i] = s.normals[i].dot(v0);
    }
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

std::size_t EmbreeScene::numTriangles() const { return impl_ ? impl_->normals.size() : 0; }

void EmbreeScene::intersect(const std::vector<Eigen::Vector3d>& origins,
                            const std::vector<Eigen::Vector3d>& directions, double t_near,
                            double t_far, std::vector<RayHit>& hits) const {
    const std::size_t n = directions.size();
    if (origins.size() != 1 && origins.size() != n) {
        throw DataError("EmbreeScene::intersect: " + std::to_string(origins.size()) +
                        " origins for " + std::to_string(n) + " directions; expected 1 or " +
                        std::to_string(n));
    }
    hits.assign(n, RayHit{});
    if (!impl_ || !impl_->scene || n == 0 || !(t_near <= t_far)) return;

    const bool shared = origins.size() == 1;
    const auto near_f = static_cast<float>(std::max(t_near, 0.0));
    const float far_f =
        std::isfinite(t_far) ? static_cast<float>(t_far) : std::numeric_limits<float>::infinity();
    const Impl& s = *impl_;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, kTaskSize),
        [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t i = range.begin(); i < range.end(); i += kStreamSize) {
                const std::size_t m = std::min(kStreamSize, range.end() - i);
                s.castStream(shared ? origins.data() : origins.data() + i, shared,
                             directions.data() + i, m, near_f, far_f, hits.data() + i);
                for (std::size_t k = 0; k < m; ++k) {
                    RayHit& h = hits[i + k];
                    if (!h.hit()) continue;
                    h.t =
                        s.refineDistance(origins[shared ? 0 : i + k], directions[i + k], h.triangle,
                                         static_cast<float>(h.t), std::max(t_near, 0.0), t_far);
                }
            }
        });
}

void EmbreeScene::Impl::castStream(const Eigen::Vector3d* origins, bool shared_origin,
                                   const Eigen::Vector3d* directions, std::size_t count,
                                   float t_near, float t_far, RayHit* hits) const {
    RTCRayHit rays[kStreamSize];
    for (std::size_t k = 0; k < count; ++k) {
        const Eigen::Vector3f o = (origins[shared_origin ? 0 : k] - offset).cast<float>();
        const Eigen::Vector3f d = directions[k].cast<float>();
        RTCRay& r = rays[k].ray;
        r.org_x = o.x();
        r.org_y = o.y();
        r.org_z = o.z();
        r.dir_x = d.x();
        r.dir_y = d.y();
        r.dir_z = d.z();
        r.tnear = t_near;
        // A zero direction is no ray: tfar < tnear makes Embree skip it.
        r.tfar = d.squaredNorm() > 0.0f ? t_far : -1.0f;
        r.time = 0.0f;
        r.mask = 0xFFFFFFFFu;  // Embree is built with ray masks: 0 would hit nothing
        r.id = static_cast<unsigned>(k);
        r.flags = 0;
        rays[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rays[k].hit.primID = RTC_INVALID_GEOMETRY_ID;
        rays[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    if (shared_origin) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect1M(scene, &context, rays, static_cast<unsigned>(count), sizeof(RTCRayHit));
    for (std::size_t k = 0; k < count; ++k) {
        if (rays[k].hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        const auto triangle = static_cast<int>(rays[k].hit.primID);
        hits[k].t = rays[k].ray.tfar;
        hits[k].triangle = triangle;
        hits[k].normal = normals[triangle];
    }
}

double EmbreeScene::Impl::refineDistance(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, int triangle,
                                         float embree_t, double t_near, double t_far) const {
    // Ray-plane intersection in double: n . (o + t d) = n . v0.
    const Eigen::Vector3d& n = normals[triangle];
    const double denom = n.dot(direction);
    const double t = embree_t;
    if (denom == 0.0) return t;
    const double exact = (plane_offsets[triangle] - n.dot(origin)) / denom;
    // Trust the plane unless it disagrees with Embree by more than float error can explain
    // (a grazing ray, where the plane solution is ill-conditioned).
    const double tolerance = 1e-3 / direction.norm() + 1e-5 * std::abs(t);
    if (!(std::abs(exact - t) <= tolerance)) return t;
    return std::clamp(exact, t_near, t_far);
}

}  // namespace lidarmesh
