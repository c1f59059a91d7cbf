#pragma once
// A path along a road (a lane centre line) as a dense 3D polyline with arc-length lookup. The
// vehicle, the moving cars and the roadside objects are all placed by arc length s along one.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh::sim {

class RoadPath {
public:
    // `points` sampled densely enough that linear interpolation is the path (<= 0.5 m apart);
    // a closed path joins the last point back to the first.
    RoadPath(std::vector<Eigen::Vector3d> points, bool closed);

    // A closed polygon (corners in the xy plane, z = 0) offset by `offset` to the right of the
    // direction of travel, with every corner rounded by a circular arc of radius `radius`.
    static RoadPath roundedLoop(const std::vector<Eigen::Vector2d>& corners, double offset,
                                double radius, double spacing = 0.25);

    double length() const { return cumulative_.back(); }
    bool closed() const { return closed_; }

    // s is wrapped into [0, length) on a closed path and clamped on an open one.
    Eigen::Vector3d position(double s) const;
    Eigen::Vector3d tangent(double s) const;  // unit, direction of travel
    // Signed curvature in the xy plane (1/m, > 0 turning left), averaged over `window` metres.
    double curvature(double s, double window = 2.0) const;
    // The unit horizontal vector to the left of the direction of travel.
    Eigen::Vector3d left(double s) const;

private:
    double wrap(double s) const;
    std::size_t segmentAt(double s) const;  // index i of the segment [i, i+1] containing s
    double heading(double s) const;

    std::vector<Eigen::Vector3d> points_;
    std::vector<double> cumulative_;  // arc length at each point; one more entry when closed
    bool closed_;
};

}  // namespace lidarmesh::sim
