// KITTI Velodyne scans (devkit_odometry readme): a headerless array of float32 records
// x y z reflectance, little-endian, metres in the LiDAR frame.
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/binary.hpp"
#include "io/detail/files.hpp"
#include "io/detail/scan_checks.hpp"
#include "io/scan_file.hpp"

namespace lidarmesh {

namespace {
constexpr std::size_t kFloatsPerPoint = 4;
constexpr const char* kLayout = "x, y, z, reflectance float32";
}  // namespace

Scan readKittiBin(const std::string& path) {
    return parseKittiBin(io_detail::readFileBytes(path), path);
}

Scan parseKittiBin(const std::string& bytes, const std::string& path) {
    const std::vector<float> values =
        io_detail::parseRawArray<float>(bytes, path, kFloatsPerPoint, kLayout);
    const std::size_t n = values.size() / kFloatsPerPoint;
    Scan scan;
    scan.points.reserve(n);
    scan.intensities.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float* v = &values[kFloatsPerPoint * i];
        scan.points.emplace_back(v[0], v[1], v[2]);
        scan.intensities.push_back(v[3]);
    }
    io_detail::dropNonFinitePoints(scan, path);
    return scan;
}

void writeKittiBin(const std::string& path, const Scan& scan) {
    const bool with_intensity = scan.intensities.size() == scan.size();
    if (!scan.intensities.empty() && !with_intensity) {
        throw DataError(path + ": the scan has " + std::to_string(scan.intensities.size()) +
                        " intensities for " + std::to_string(scan.size()) +
                        " points; expected none or one per point");
    }
    AtomicFile file(path);
    {
        io_detail::BinaryWriter out(file.stream());
        for (std::size_t i = 0; i < scan.size(); ++i) {
            const Eigen::Vector3d& p = scan.points[i];
            out.put(static_cast<float>(p.x()));
            out.put(static_cast<float>(p.y()));
            out.put(static_cast<float>(p.z()));
            out.put(with_intensity ? scan.intensities[i] : 0.0f);
        }
    }
    file.commit();
}

}  // namespace lidarmesh
