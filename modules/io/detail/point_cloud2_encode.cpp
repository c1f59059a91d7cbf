// encodePointCloud2: a Scan in one of the drivers' PointCloud2 layouts (point_layout.hpp). The
// offsets follow the drivers' PCL point types (16-byte aligned x y z, then the rest).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "io/detail/point_cloud2.hpp"

namespace lidarmesh::io_detail {

namespace {

using sensor_msgs::PointField;

struct FieldSpec {
    const char* name;
    std::uint32_t offset;
    std::uint8_t datatype;
};

struct LayoutSpec {
    std::vector<FieldSpec> fields;
    std::uint32_t point_step;
};

const LayoutSpec& layoutSpec(PointLayout layout) {
    static const LayoutSpec velodyne{{{"x", 0, PointField::FLOAT32},
                                      {"y", 4, PointField::FLOAT32},
                                      {"z", 8, PointField::FLOAT32},
                                      {"intensity", 16, PointField::FLOAT32},
                                      {"ring", 20, PointField::UINT16},
                                      {"time", 24, PointField::FLOAT32}},
                                     32};
    static const LayoutSpec ouster{{{"x", 0, PointField::FLOAT32},
                                    {"y", 4, PointField::FLOAT32},
                                    {"z", 8, PointField::FLOAT32},
                                    {"intensity", 16, PointField::FLOAT32},
                                    {"t", 20, PointField::UINT32},
                                    {"reflectivity", 24, PointField::UINT16},
                                    {"ring", 26, PointField::UINT16},
                                    {"ambient", 28, PointField::UINT16},
                                    {"range", 32, PointField::UINT32}},
                                   48};
    static const LayoutSpec hesai{{{"x", 0, PointField::FLOAT32},
                                   {"y", 4, PointField::FLOAT32},
                                   {"z", 8, PointField::FLOAT32},
                                   {"intensity", 16, PointField::FLOAT32},
                                   {"timestamp", 24, PointField::FLOAT64},
                                   {"ring", 32, PointField::UINT16}},
                                  48};
    static const LayoutSpec livox{{{"x", 0, PointField::FLOAT32},
                                   {"y", 4, PointField::FLOAT32},
                                   {"z", 8, PointField::FLOAT32},
                                   {"intensity", 12, PointField::FLOAT32},
                                   {"tag", 16, PointField::UINT8},
                                   {"line", 17, PointField::UINT8},
                                   {"offset_time", 20, PointField::UINT32}},
                                  24};
    static const LayoutSpec xyzi{{{"x", 0, PointField::FLOAT32},
                                  {"y", 4, PointField::FLOAT32},
                                  {"z", 8, PointField::FLOAT32},
                                  {"intensity", 12, PointField::FLOAT32}},
                                 16};
    switch (layout) {
        case PointLayout::velodyne:
            return velodyne;
        case PointLayout::ouster:
            return ouster;
        case PointLayout::hesai:
            return hesai;
        case PointLayout::livox:
            return livox;
        case PointLayout::xyzi:
            break;
    }
    return xyzi;
}

template <class T>
void put(std::uint8_t* point, std::uint32_t offset, T value) {
    std::memcpy(point + offset, &value, sizeof(T));
}

std::uint32_t nanoseconds(double seconds) {
    return static_cast<std::uint32_t>(std::lround(std::max(seconds, 0.0) * 1e9));
}

// One point's fields beyond x y z intensity (the ring fields stay 0).
void putTime(std::uint8_t* point, PointLayout layout, double t, double stamp) {
    switch (layout) {
        case PointLayout::velodyne:
            put(point, 24, static_cast<float>(t));
            break;
        case PointLayout::ouster:
            put(point, 20, nanoseconds(t));
            break;
        case PointLayout::hesai:
            put(point, 24, stamp + t);
            break;
        case PointLayout::livox:
            put(point, 20, nanoseconds(t));
            break;
        case PointLayout::xyzi:
            break;
    }
}

}  // namespace

sensor_msgs::PointCloud2 encodePointCloud2(const Scan& scan, PointLayout layout,
                                           const std::string& frame_id, const std::string& where) {
    if (hasPointTimes(layout) && !scan.hasTimes()) {
        throw DataError(where + ": the " + toString(layout) +
                        " layout carries per-point times and the scan has none; use xyzi");
    }
    const LayoutSpec& spec = layoutSpec(layout);
    sensor_msgs::PointCloud2 msg;
    msg.header.stamp = ros::Time(scan.stamp);
    msg.header.frame_id = frame_id;
    for (const FieldSpec& f : spec.fields) {
        PointField field;
        field.name = f.name;
        field.offset = f.offset;
        field.datatype = f.datatype;
        field.count = 1;
        msg.fields.push_back(field);
    }
    const bool organised = scan.isOrganised();
    msg.height = organised ? static_cast<std::uint32_t>(scan.height) : 1;
    msg.width = organised ? static_cast<std::uint32_t>(scan.width)
                          : static_cast<std::uint32_t>(scan.size());
    msg.is_bigendian = false;
    msg.point_step = spec.point_step;
    msg.row_step = msg.width * msg.point_step;
    msg.is_dense = !organised;
    const std::size_t cells = std::size_t{msg.width} * msg.height;
    msg.data.assign(cells * msg.point_step, 0);
    if (organised) {
        constexpr float nan = std::numeric_limits<float>::quiet_NaN();
        for (std::size_t c = 0; c < cells; ++c) {
            std::uint8_t* point = msg.data.data() + c * msg.point_step;
            for (std::uint32_t offset : {0u, 4u, 8u}) put(point, offset, nan);
        }
    }
    const double stamp = msg.header.stamp.toSec();
    const bool intensities = scan.intensities.size() == scan.size();
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const std::size_t cell = organised ? static_cast<std::size_t>(scan.pixels[i]) : i;
        std::uint8_t* point = msg.data.data() + cell * msg.point_step;
        const Eigen::Vector3d& p = scan.points[i];
        put(point, 0, static_cast<float>(p.x()));
        put(point, 4, static_cast<float>(p.y()));
        put(point, 8, static_cast<float>(p.z()));
        put(point, spec.fields[3].offset, intensities ? scan.intensities[i] : 0.0f);
        if (scan.hasTimes()) putTime(point, layout, scan.times[i], stamp);
        if (layout == PointLayout::ouster) {
            put(point, 32, static_cast<std::uint32_t>(std::lround(p.norm() * 1000.0)));
        }
    }
    return msg;
}

}  // namespace lidarmesh::io_detail
