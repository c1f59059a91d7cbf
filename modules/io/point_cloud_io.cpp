#include "io/point_cloud_io.hpp"

#include "io/detail/ply_writer.hpp"
#include "io/scan_file.hpp"

namespace lidarmesh {

void writePointCloudPly(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>* normals,
                        const std::map<std::string, std::vector<double>>* attributes) {
    io_detail::writeBinaryPly(path, io_detail::PlyVertices{points, normals, attributes}, nullptr);
}

std::vector<Eigen::Vector3d> readPointCloud(const std::string& path) {
    return readScanFile(path).points;
}

}  // namespace lidarmesh
