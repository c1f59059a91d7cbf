#pragma once
// Points with optional normals, in one frame (usually the world frame of a map).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

struct PointCloud {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;  // empty, or one per point; zero = no valid normal

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
    bool hasNormals() const { return !points.empty() && normals.size() == points.size(); }
};

}  // namespace lidarmesh
