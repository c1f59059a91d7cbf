// PCD scans through PCL. Read as the untyped pcl::PCLPointCloud2 rather than a
// pcl::PointCloud<PointXYZI>, so that any field type (float32 or float64 coordinates, integer
// intensities) and any subset of the optional fields is read without a conversion warning.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "core/error.hpp"
#include "io/detail/scan_readers.hpp"

namespace lidarmesh::io_detail {

namespace {

// One named field of every point of the cloud, converted to double.
class FieldReader {
public:
    FieldReader(const pcl::PCLPointCloud2& cloud, const pcl::PCLPointField& field)
        : cloud_(cloud), field_(field) {}

    double at(std::size_t row, std::size_t col) const {
        const std::uint8_t* p =
            cloud_.data.data() + row * cloud_.row_step + col * cloud_.point_step + field_.offset;
        switch (field_.datatype) {
            case pcl::PCLPointField::INT8:
                return load<std::int8_t>(p);
            case pcl::PCLPointField::UINT8:
                return load<std::uint8_t>(p);
            case pcl::PCLPointField::INT16:
                return load<std::int16_t>(p);
            case pcl::PCLPointField::UINT16:
                return load<std::uint16_t>(p);
            case pcl::PCLPointField::INT32:
                return load<std::int32_t>(p);
            case pcl::PCLPointField::UINT32:
                return load<std::uint32_t>(p);
            case pcl::PCLPointField::FLOAT64:
                return load<double>(p);
            default:
                return load<float>(p);
        }
    }

private:
    template <class T>
    static double load(const std::uint8_t* p) {
        T v;
        std::memcpy(&v, p, sizeof(T));
        return static_cast<double>(v);
    }
    const pcl::PCLPointCloud2& cloud_;
    const pcl::PCLPointField& field_;
};

// PCL 1.13 crashes instead of failing on a PCD header without FIELDS, e.g. an empty or
// non-PCD file (PCL issue #5854, fixed in 1.14), so the header is checked here first. Returns
// the number of points it declares.
std::size_t checkPcdHeader(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path + ": file not found or not readable");
    bool has_fields = false;
    long long points = -1;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string key, first;
        words >> key;
        if (key.empty() || key[0] == '#') continue;
        if (key == "FIELDS") has_fields = static_cast<bool>(words >> first);
        if (key == "POINTS") words >> points;
        if (key == "DATA") {
            if (!has_fields) throw DataError(path + ": the PCD header has no FIELDS line");
            return points < 0 ? 1 : static_cast<std::size_t>(points);  // PCL derives it
        }
    }
    throw DataError(path +
                    ": not a PCD file (no DATA line; a PCD header has VERSION, FIELDS, "
                    "SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
}

std::size_t sizeOf(std::uint8_t datatype) {
    switch (datatype) {
        case pcl::PCLPointField::INT8:
        case pcl::PCLPointField::UINT8:
            return 1;
        case pcl::PCLPointField::INT16:
        case pcl::PCLPointField::UINT16:
            return 2;
        case pcl::PCLPointField::INT32:
        case pcl::PCLPointField::UINT32:
        case pcl::PCLPointField::FLOAT32:
            return 4;
        case pcl::PCLPointField::FLOAT64:
            return 8;
        default:
            return 0;
    }
}

// The field, checked to be a known type that lies inside a point (PCL passes a SIZE / TYPE
// pair it does not know, e.g. "SIZE 1 TYPE F", as an unknown datatype).
std::optional<FieldReader> field(const std::string& path, const pcl::PCLPointCloud2& cloud,
                                 const std::string& name) {
    for (const auto& f : cloud.fields) {
        if (f.name != name) continue;
        const std::size_t size = sizeOf(f.datatype);
        if (size == 0 || f.count < 1 || std::size_t{f.offset} + size > cloud.point_step) {
            throw DataError(path + ": the PCD field '" + name +
                            "' has an invalid SIZE / TYPE / COUNT; valid: SIZE 1, 2 or 4 with "
                            "TYPE I or U, SIZE 4 or 8 with TYPE F, COUNT >= 1");
        }
        return FieldReader(cloud, f);
    }
    return std::nullopt;
}

}  // namespace

Scan readPcdScan(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw DataError(path + ": file not found");
    if (checkPcdHeader(path) == 0) return Scan{};  // readScanFile reports the empty scan
    pcl::PCLPointCloud2 cloud;
    if (pcl::io::loadPCDFile(path, cloud) < 0) {
        throw DataError(path + ": PCL cannot read this PCD file (bad header or truncated data)");
    }
    const std::size_t needed = cloud.height == 0
                                   ? 0
                                   : (cloud.height - 1) * std::size_t{cloud.row_step} +
                                         std::size_t{cloud.width} * cloud.point_step;
    if (cloud.data.size() < needed) {
        throw DataError(path + ": the PCD data is shorter than its header's " +
                        std::to_string(cloud.width) + " x " + std::to_string(cloud.height) +
                        " points");
    }
    const auto x = field(path, cloud, "x"), y = field(path, cloud, "y"),
               z = field(path, cloud, "z");
    if (!x || !y || !z) throw DataError(path + ": the PCD file has no x, y, z fields");
    const auto nx = field(path, cloud, "normal_x"), ny = field(path, cloud, "normal_y"),
               nz = field(path, cloud, "normal_z");
    const auto intensity = field(path, cloud, "intensity");

    Scan scan;
    const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
    scan.points.reserve(n);
    for (std::size_t r = 0; r < cloud.height; ++r) {
        for (std::size_t c = 0; c < cloud.width; ++c) {
            scan.points.emplace_back(x->at(r, c), y->at(r, c), z->at(r, c));
            if (nx && ny && nz) scan.normals.emplace_back(nx->at(r, c), ny->at(r, c), nz->at(r, c));
            if (intensity) scan.intensities.push_back(static_cast<float>(intensity->at(r, c)));
        }
    }
    // An organised cloud (height > 1, PCL's convention) keeps its pixel grid, so that the
    // points left after dropping its NaN ones still know where they were.
    if (cloud.height > 1) {
        scan.width = static_cast<int>(cloud.width);
        scan.height = static_cast<int>(cloud.height);
        scan.pixels.resize(n);
        for (std::size_t i = 0; i < n; ++i) scan.pixels[i] = static_cast<int>(i);
    }
    return scan;
}

}  // namespace lidarmesh::io_detail
