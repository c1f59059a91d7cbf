#pragma once
// Which triangles of a mesh lie within `distance` of a point: a grid of triangles (each one
// filed under every cell its bounding box, grown by `distance`, touches) and the exact
// point-triangle distance (Ericson, "Real-Time Collision Detection", Sec. 5.1.5). The grid is
// flat: the occupied cells' keys sorted, each with its range of one list of triangles (one
// sort where a hash table of lists made an allocation a cell: that was a third of the
// decimation's error check, fusion/mesh_decimation.hpp).

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"

namespace lidarmesh::fusion_detail {

// The point of triangle (a, b, c) nearest to p.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class SurfaceIndex {
public:
    // Files the triangles `ids` of `mesh`, which must outlive the index (and, for nearest(),
    // have triangle normals). Only queries inside the box [lo, hi] will be made: cells outside
    // it stay empty (a large triangle is not filed across kilometres). `cell` is the edge of
    // the hash cells, 0 for max(2 distance, 0.5 m): any size gives the same answers, as each
    // triangle is filed under every cell within `distance` of its box; small cells hold fewer
    // triangles to test, large ones file each triangle fewer times.
    SurfaceIndex(const TriangleMesh& mesh, const std::vector<int>& ids, double distance,
                 const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell = 0.0);

    // Calls visit(triangle) for each filed triangle within `distance` of p.
    void forEachNear(const Eigen::Vector3d& p, const std::function<void(int)>& visit) const;
    // The squared distance from p to the nearest filed triangle if it is within `distance`,
    // +infinity otherwise. With `good_enough` (a squared distance), the search may stop at the
    // first triangle at most that far and return its distance: a result above good_enough is
    // always the exact nearest one.
    double nearestSquaredDistance(const Eigen::Vector3d& p, double good_enough = -1.0) const;
    // The filed triangle nearest to p within `distance` whose unit normal has a dot product of
    // at least `min_cos` with `normal`, and whose closest point to p is off p by at most
    // `max_lateral` across its normal (p lies over the triangle, not beyond its edge); -1 if
    // there is none.
    int nearest(const Eigen::Vector3d& p, const Eigen::Vector3d& normal, double min_cos,
                double max_lateral) const;

private:
    Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
    // The key of a cell given relative to box_lo_ (inside the box).
    std::uint64_t keyOf(const Eigen::Vector3i& cell) const;
    // The slots filed under p's cell: [first, last) of slots_, empty outside the box.
    std::pair<const int*, const int*> cellSlots(const Eigen::Vector3d& p) const;

    const TriangleMesh& mesh_;
    double distance_;
    double cell_;
    // The filed triangles; the cells hold positions in this list, and per position the centre
    // and radius of a sphere holding the triangle (a lower bound on its distance that is
    // cheaper than the exact one).
    std::vector<int> ids_;
    std::vector<Eigen::Vector4d> spheres_;
    Eigen::Vector3i box_lo_, box_size_;     // the box's first cell and its extent in cells
    std::vector<std::uint64_t> cell_keys_;  // occupied cells, sorted
    std::vector<std::uint32_t> cell_start_; // cell k's slots: [cell_start_[k], cell_start_[k+1])
    std::vector<int> slots_;
};

}  // namespace lidarmesh::fusion_detail
