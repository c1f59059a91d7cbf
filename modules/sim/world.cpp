#include "sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/mesh_builder.hpp"

namespace lidarmesh::sim {

SE3 MovingObject::poseAt(double t) const {
    const double s = start + speed * t;
    const Eigen::Vector3d forward = path->tangent(s);
    const Eigen::Vector3d left = path->left(s);
    Eigen::Matrix3d R;
    R.col(0) = forward;
    R.col(1) = left;
    R.col(2) = forward.cross(left);
    return SE3(R, path->position(s));
}

TriangleMesh World::movingMeshAt(double t) const {
    TriangleMesh mesh;
    MeshBuilder builder(mesh);
    for (const MovingObject& object : moving) {
        const SE3 pose = object.poseAt(t);
        Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
        iso.linear() = pose.rotation();
        iso.translation() = pose.translation();
        builder.addMesh(object.mesh, iso);
    }
    return mesh;
}

void World::markFoliage(const TriangleRange& leaves) {
    alignFoliage();
    std::fill(foliage.begin() + static_cast<std::ptrdiff_t>(leaves.first),
              foliage.begin() + static_cast<std::ptrdiff_t>(leaves.end), std::uint8_t{1});
}

void World::alignFoliage() { foliage.resize(static_mesh.triangles.size(), 0); }

}  // namespace lidarmesh::sim
