#pragma once
// How well a set of points fits one plane, as the PPM paper judges its mesh of a flat wall
// (Cahier et al. 2011, Sec. 5, Fig. 3): fit a plane to the vertices by least squares and take
// the correlation coefficient between the mesh and the plane. The plane is the total
// least-squares one (through the centroid, normal along the smallest principal axis). The
// correlation compares, point by point, the range seen from `origin` (the optical centre) with
// the range of the plane along the same ray: it is 1 for points exactly on a plane and falls
// as noise grows against the range variation across the view. (Depth along the optical axis
// would not do: a wall facing the camera has the same depth everywhere.)

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

struct PlaneFit {
    std::size_t points = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, towards `origin`
    double rms = 0.0;          // RMS distance of the points to the plane [m]
    double correlation = 0.0;  // Pearson r of point range vs plane range along the same ray
};

// Fewer than 3 points, or all of them on one line, give points = n and the rest zero.
PlaneFit fitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin);

}  // namespace lidarmesh
