#pragma once
// First-hit ray casting against a committed triangle scene: what the ray_cast association needs
// from a map's target. EmbreeScene builds one from a flat TriangleMesh; EmbreeBlockScene is kept
// up to date block by block by map: {type: tsdf_blocks}, so a map can hand the association a
// scene it has already committed instead of a mesh to build a BVH from every frame.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

struct RayHit {
    double t = -1.0;    // ray parameter of the hit, in units of |direction|; -1 = no hit
    int triangle = -1;  // the hit triangle's index in its geometry; -1 = no hit
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit geometric normal, as wound
    bool hit() const { return triangle >= 0; }
};

class RayCaster {
public:
    virtual ~RayCaster() = default;
    // Casts the rays origins[i or 0] + t * directions[i], t in [t_near, t_far]. `origins` has
    // one element (a shared origin) or one per direction. Directions need not be unit length.
    // hits is resized to directions.size().
    virtual void intersect(const std::vector<Eigen::Vector3d>& origins,
                           const std::vector<Eigen::Vector3d>& directions, double t_near,
                           double t_far, std::vector<RayHit>& hits) const = 0;
    virtual std::size_t numTriangles() const = 0;
};

}  // namespace lidarmesh
