#pragma once
// Appends simple solids to a triangle mesh. Every face is wound counter-clockwise seen from
// outside, so TriangleMesh::computeTriangleNormals() gives outward normals. Faces that would
// rest on the ground or against another solid can be left out (`bottom = false`): nobody can
// see them, and they would only add hidden triangles.

#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::sim {

// The triangles [first, end) that some builder calls appended.
struct TriangleRange {
    std::size_t first = 0, end = 0;
};

class MeshBuilder {
public:
    explicit MeshBuilder(TriangleMesh& mesh) : mesh_(mesh) {}

    int addVertex(const Eigen::Vector3d& v);
    void addTriangle(int a, int b, int c);
    // A planar quad a b c d, counter-clockwise seen from the side its normal points to.
    void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 const Eigen::Vector3d& d);

    // A box with the given centre of its bottom face, size (x, y, z) and heading (rotation
    // about z); `bottom` adds the bottom face.
    void addBox(const Eigen::Vector3d& base_centre, const Eigen::Vector3d& size, double heading,
                bool bottom = false);
    // A box given by its 8 corners: bottom face 0-3 and top face 4-7, both counter-clockwise
    // seen from above, corner k + 4 above corner k (tapered boxes, car cabins).
    void addHexahedron(const Eigen::Vector3d (&corners)[8], bool bottom = false);
    // An upright cylinder (`segments` sides) from `base_centre` up by `height`, with a top cap.
    void addCylinder(const Eigen::Vector3d& base_centre, double radius, double height,
                     int segments);
    // A cylinder along `axis` (unit) centred at `centre`, both caps (wheels).
    void addCylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                          double length, int segments);
    // An icosphere (subdivided icosahedron) scaled per axis: tree crowns, bushes.
    void addEllipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                      int subdivisions);
    // A gable roof over the rectangle of half extents (hx, hy) centred at `base_centre`, ridge
    // along the local x axis, `height` above the base.
    void addGableRoof(const Eigen::Vector3d& base_centre, double hx, double hy, double height,
                      double heading);

    // Appends another mesh moved by `pose` (local to world).
    void addMesh(const TriangleMesh& local, const Eigen::Isometry3d& pose);

    TriangleMesh& mesh() { return mesh_; }
    std::size_t numTriangles() const { return mesh_.triangles.size(); }

private:
    TriangleMesh& mesh_;
};

}  // namespace lidarmesh::sim
