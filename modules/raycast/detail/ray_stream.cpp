#include "raycast/detail/ray_stream.hpp"

namespace lidarmesh::raycast_detail {

void HitSurface::assign(const TriangleMesh& mesh, const unsigned* embree_indices,
                        bool interpolate) {
    // New vectors rather than assigned ones: a block's surface is replaced every few scans,
    // and an assigned vector would keep the capacity of its largest mesh so far.
    vertices = std::vector<Eigen::Vector3d>(mesh.vertices);
    std::vector<Eigen::Vector3f> normals;
    if (interpolate && mesh.vertex_normals.size() == mesh.vertices.size()) {
        normals.reserve(mesh.vertices.size());
        for (const Eigen::Vector3d& n : mesh.vertex_normals) normals.push_back(n.cast<float>());
    }
    vertex_normals = std::move(normals);
    indices = embree_indices;
    triangles = mesh.triangles.size();
}

void castStream(RTCScene scene, const Eigen::Vector3d& offset, const Eigen::Vector3d* origins,
                bool shared_origin, const Eigen::Vector3d* directions, std::size_t count,
                float t_near, float t_far, StreamHit* hits) {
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
        hits[k].geometry = rays[k].hit.geomID;
        hits[k].triangle = rays[k].hit.primID;
        hits[k].t = rays[k].ray.tfar;
        hits[k].u = rays[k].hit.u;
        hits[k].v = rays[k].hit.v;
    }
}

double refineDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      const Eigen::Vector3d& normal, double plane_offset, float embree_t,
                      double t_near, double t_far) {
    // Ray-plane intersection in double: n . (o + t d) = n . v0.
    const double denom = normal.dot(direction);
    const double t = embree_t;
    if (denom == 0.0) return t;
    const double exact = (plane_offset - normal.dot(origin)) / denom;
    const double tolerance = 1e-3 / direction.norm() + 1e-5 * std::abs(t);
    if (!(std::abs(exact - t) <= tolerance)) return t;
    return std::clamp(exact, t_near, t_far);
}

}  // namespace lidarmesh::raycast_detail
