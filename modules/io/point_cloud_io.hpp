#pragma once
// Point clouds (maps, sampled surfaces) as files.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

// Binary little-endian PLY with a vertex element only: x y z float64, nx ny nz float32 when
// `normals` is given, one float32 property per attribute (named by its key). `normals` and
// each attribute must have one value per point. Written atomically; DataError on failure.
void writePointCloudPly(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>* normals = nullptr,
                        const std::map<std::string, std::vector<double>>* attributes = nullptr);

// The points of a .ply, .pcd or KITTI .bin file, with the checks of readScanFile (at least one
// point, all finite).
std::vector<Eigen::Vector3d> readPointCloud(const std::string& path);

}  // namespace lidarmesh
