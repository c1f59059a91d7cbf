#pragma once
// The ray casting shared by EmbreeScene and EmbreeBlockScene: rays in streams of
// rtcIntersect1M on all cores (TBB), each hit's distance then recomputed in double precision
// from the plane of the hit triangle, so Embree (float) only decides *which* triangle is hit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Core>

#include "core/error.hpp"
#include "core/triangle_mesh.hpp"
#include "raycast/ray_caster.hpp"

namespace lidarmesh::raycast_detail {

// A geometry's vertices in double (and its vertex normals, or none), beside Embree's float
// copy: a hit's triangle plane, unit normal n (as wound) and n . v0, is computed from them when
// the hit is found. Per triangle this costs 3 indices, kept by Embree (`indices`, its index
// buffer), rather than a plane and three corner normals stored ahead (68 bytes): a scene
// holds ~1 M triangles and a scan hits ~50 k of them. With vertex normals, a hit reports the
// normal interpolated at its barycentric coordinates (Phong 1975), which varies continuously
// across the mesh, while its distance still comes from the plane.
struct HitSurface {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3f> vertex_normals;  // one a vertex, or none
    const unsigned* indices = nullptr;            // 3 a triangle, owned by the Embree geometry
    std::size_t triangles = 0;

    // The mesh's vertices, and its vertex normals with `interpolate` (if it has them).
    void assign(const TriangleMesh& mesh, const unsigned* embree_indices, bool interpolate);
    std::size_t size() const { return triangles; }
    // The plane of triangle `tri`: its unit normal (zero if degenerate) and n . v0.
    std::pair<Eigen::Vector3d, double> plane(unsigned tri) const {
        const unsigned* t = indices + 3 * std::size_t{tri};
        const Eigen::Vector3d& v0 = vertices[t[0]];
        const Eigen::Vector3d c = (vertices[t[1]] - v0).cross(vertices[t[2]] - v0);
        const double len = c.norm();
        const Eigen::Vector3d n = len > 0.0 ? Eigen::Vector3d(c / len) : Eigen::Vector3d::Zero();
        return {n, n.dot(v0)};
    }
    // The normal reported for a hit of triangle `tri` at barycentric (u, v) (Embree's), whose
    // plane normal is `facet`.
    Eigen::Vector3d hitNormal(unsigned tri, float u, float v, const Eigen::Vector3d& facet) const {
        if (vertex_normals.empty()) return facet;
        const unsigned* t = indices + 3 * std::size_t{tri};
        const Eigen::Vector3f n = (1.0F - u - v) * vertex_normals[t[0]] + u * vertex_normals[t[1]] +
                                  v * vertex_normals[t[2]];
        const float length = n.norm();
        return length > 0.0F ? Eigen::Vector3d((n / length).cast<double>()) : facet;
    }
};

// Rays per rtcIntersect1M call: large enough for Embree to sort the stream into packets,
// small enough to live on the stack.
constexpr std::size_t kStreamSize = 256;
// Rays per TBB task.
constexpr std::size_t kTaskSize = 4 * kStreamSize;

struct StreamHit {
    unsigned geometry = RTC_INVALID_GEOMETRY_ID;
    unsigned triangle = RTC_INVALID_GEOMETRY_ID;
    float t = 0.0F;
    float u = 0.0F, v = 0.0F;  // barycentric coordinates of the hit
};

// One rtcIntersect1M call of `count` <= kStreamSize rays; origins are shifted by -offset.
void castStream(RTCScene scene, const Eigen::Vector3d& offset, const Eigen::Vector3d* origins,
                bool shared_origin, const Eigen::Vector3d* directions, std::size_t count,
                float t_near, float t_far, StreamHit* hits);

// The hit's t from the ray-plane intersection in double, unless it disagrees with Embree by
// more than float error can explain (a grazing ray, where the plane is ill-conditioned).
double refineDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      const Eigen::Vector3d& normal, double plane_offset, float embree_t,
                      double t_near, double t_far);

// RayCaster::intersect on a committed scene; surface_of(geometry id) -> const HitSurface&.
template <class SurfaceOf>
void castRays(RTCScene scene, const Eigen::Vector3d& offset,
              const std::vector<Eigen::Vector3d>& origins,
              const std::vector<Eigen::Vector3d>& directions, double t_near, double t_far,
              std::vector<RayHit>& hits, const SurfaceOf& surface_of) {
    const std::size_t n = directions.size();
    if (origins.size() != 1 && origins.size() != n) {
        throw DataError("RayCaster::intersect: " + std::to_string(origins.size()) +
                        " origins for " + std::to_string(n) + " directions; expected 1 or " +
                        std::to_string(n));
    }
    hits.assign(n, RayHit{});
    if (!scene || n == 0 || !(t_near <= t_far)) return;
    const bool shared = origins.size() == 1;
    const double near_d = std::max(t_near, 0.0);
    const auto near_f = static_cast<float>(near_d);
    const float far_f =
        std::isfinite(t_far) ? static_cast<float>(t_far) : std::numeric_limits<float>::infinity();
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, kTaskSize),
        [&](const tbb::blocked_range<std::size_t>& range) {
            StreamHit stream[kStreamSize];
            for (std::size_t i = range.begin(); i < range.end(); i += kStreamSize) {
                const std::size_t m = std::min(kStreamSize, range.end() - i);
                castStream(scene, offset, shared ? origins.data() : origins.data() + i, shared,
                           directions.data() + i, m, near_f, far_f, stream);
                for (std::size_t k = 0; k < m; ++k) {
                    if (stream[k].geometry == RTC_INVALID_GEOMETRY_ID) continue;
                    const HitSurface& surface = surface_of(stream[k].geometry);
                    const unsigned tri = stream[k].triangle;
                    const auto [normal, offset_along_normal] = surface.plane(tri);
                    RayHit& h = hits[i + k];
                    h.triangle = static_cast<int>(tri);
                    h.normal = surface.hitNormal(tri, stream[k].u, stream[k].v, normal);
                    h.t = refineDistance(origins[shared ? 0 : i + k], directions[i + k], normal,
                                         offset_along_normal, stream[k].t, near_d, t_far);
                }
            }
        });
}

}  // namespace lidarmesh::raycast_detail
