// decodePointCloud2: any PointCloud2 with x y z (float32 or float64), intensity of any numeric
// type, and per-point times in one of the drivers' fields (point_layout.hpp).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/detail/point_cloud2.hpp"
#include "io/detail/scan_checks.hpp"

namespace lidarmesh::io_detail {

namespace {

using sensor_msgs::PointField;

const char* typeName(std::uint8_t datatype) {
    static const char* names[] = {"?",     "int8",   "uint8",   "int16",  "uint16",
                                  "int32", "uint32", "float32", "float64"};
    return datatype >= 1 && datatype <= 8 ? names[datatype] : "?";
}

std::size_t typeSize(std::uint8_t datatype) {
    static const std::size_t sizes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
    return datatype <= 8 ? sizes[datatype] : 0;
}

struct Field {
    std::string name;
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;

    double at(const std::uint8_t* point) const {
        const std::uint8_t* p = point + offset;
        switch (datatype) {
            case PointField::INT8:
                return load<std::int8_t>(p);
            case PointField::UINT8:
                return load<std::uint8_t>(p);
            case PointField::INT16:
                return load<std::int16_t>(p);
            case PointField::UINT16:
                return load<std::uint16_t>(p);
            case PointField::INT32:
                return load<std::int32_t>(p);
            case PointField::UINT32:
                return load<std::uint32_t>(p);
            case PointField::FLOAT32:
                return load<float>(p);
            default:
                return load<double>(p);
        }
    }

    template <class T>
    static double load(const std::uint8_t* p) {
        T v;
        std::memcpy(&v, p, sizeof(T));
        return static_cast<double>(v);
    }
};

class Fields {
public:
    Fields(const sensor_msgs::PointCloud2& msg, const std::string& where)
        : msg_(msg), where_(where) {
        for (const PointField& f : msg.fields) {
            names_ += (names_.empty() ? "" : " ") + f.name;
        }
    }

    // The field `name` if the cloud has it; DataError if its datatype is not one of `valid`
    // (0 = any numeric type) or it does not fit in a point.
    std::optional<Field> find(const std::string& name, std::vector<std::uint8_t> valid) const {
        const auto it = std::find_if(msg_.fields.begin(), msg_.fields.end(),
                                     [&](const PointField& f) { return f.name == name; });
        if (it == msg_.fields.end()) return std::nullopt;
        const std::size_t size = typeSize(it->datatype);
        if (size == 0) {
            throw DataError(where_ + ": field '" + name + "' has datatype " +
                            std::to_string(it->datatype) +
                            ", not a PointField type; valid: 1-8 (int8 ... float64)");
        }
        if (!valid.empty() && std::find(valid.begin(), valid.end(), it->datatype) == valid.end()) {
            std::string expected;
            for (const auto v : valid)
                expected += (expected.empty() ? "" : " or ") + std::string(typeName(v));
            throw DataError(where_ + ": field '" + name + "' is " + typeName(it->datatype) +
                            "; lidarmesh reads it as " + expected);
        }
        if (std::size_t{it->offset} + size > msg_.point_step) {
            throw DataError(where_ + ": field '" + name + "' (" + typeName(it->datatype) +
                            " at byte " + std::to_string(it->offset) +
                            ") does not fit in a point of point_step " +
                            std::to_string(msg_.point_step) + " bytes");
        }
        return Field{name, it->offset, it->datatype};
    }

    Field require(const std::string& name, std::vector<std::uint8_t> valid) const {
        if (auto f = find(name, std::move(valid))) return *f;
        throw DataError(where_ + ": no field '" + name + "' (fields: " +
                        (names_.empty() ? "none" : names_) + "); a point cloud needs x, y and z");
    }

    const std::string& names() const { return names_; }

private:
    const sensor_msgs::PointCloud2& msg_;
    const std::string& where_;
    std::string names_;
};

// The per-point time field and how to turn its value into seconds since the stamp.
struct TimeField {
    Field field;
    double scale = 1.0;     // to seconds
    bool absolute = false;  // seconds since the epoch, not since the stamp
    const char* meaning = "";
};

std::optional<TimeField> findTimeField(const Fields& fields) {
    using F = PointField;
    if (auto f = fields.find("time", {F::FLOAT32, F::FLOAT64})) {
        return TimeField{*f, 1.0, false, "velodyne: time, seconds since the stamp"};
    }
    if (auto f = fields.find("t", {F::UINT32})) {
        return TimeField{*f, 1e-9, false, "ouster: t, nanoseconds since the stamp"};
    }
    if (auto f = fields.find("offset_time", {F::UINT32})) {
        return TimeField{*f, 1e-9, false, "livox: offset_time, nanoseconds since the stamp"};
    }
    if (auto f = fields.find("timestamp", {F::FLOAT64})) {
        return TimeField{*f, 1.0, true, "hesai: timestamp, absolute seconds"};
    }
    return std::nullopt;
}

void checkSize(const sensor_msgs::PointCloud2& msg, const std::string& where) {
    if (msg.is_bigendian) {
        throw DataError(where + ": big-endian point data; lidarmesh reads little-endian clouds");
    }
    const std::size_t row = std::size_t{msg.width} * msg.point_step;
    if (msg.row_step < row) {
        throw DataError(where + ": row_step " + std::to_string(msg.row_step) +
                        " is less than width x point_step (" + std::to_string(msg.width) + " x " +
                        std::to_string(msg.point_step) + ")");
    }
    const std::size_t expected = std::size_t{msg.row_step} * msg.height;
    if (msg.data.size() < expected) {
        throw DataError(where + ": truncated message: its data holds " +
                        withThousands(msg.data.size()) + " bytes, its header says " +
                        std::to_string(msg.height) + " rows of " + withThousands(msg.row_step) +
                        " bytes (" + withThousands(expected) + ")");
    }
}

}  // namespace

Scan decodePointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& where,
                       CloudFields* found) {
    using F = PointField;
    const Fields fields(msg, where);
    const Field x = fields.require("x", {F::FLOAT32, F::FLOAT64});
    const Field y = fields.require("y", {F::FLOAT32, F::FLOAT64});
    const Field z = fields.require("z", {F::FLOAT32, F::FLOAT64});
    const std::optional<Field> intensity = fields.find("intensity", {});
    const std::optional<TimeField> time = findTimeField(fields);
    checkSize(msg, where);

    Scan scan;
    scan.stamp = msg.header.stamp.toSec();
    const std::size_t n = std::size_t{msg.width} * msg.height;
    scan.points.reserve(n);
    if (intensity) scan.intensities.reserve(n);
    if (time) scan.times.reserve(n);
    for (std::uint32_t r = 0; r < msg.height; ++r) {
        const std::uint8_t* row = msg.data.data() + std::size_t{r} * msg.row_step;
        for (std::uint32_t c = 0; c < msg.width; ++c) {
            const std::uint8_t* point = row + std::size_t{c} * msg.point_step;
            scan.points.emplace_back(x.at(point), y.at(point), z.at(point));
            if (intensity) scan.intensities.push_back(static_cast<float>(intensity->at(point)));
            if (time) {
                const double v = time->field.at(point) * time->scale;
                scan.times.push_back(time->absolute ? v - scan.stamp : v);
            }
        }
    }
    if (msg.height > 1) {
        scan.width = static_cast<int>(msg.width);
        scan.height = static_cast<int>(msg.height);
        scan.pixels.resize(n);
        for (std::size_t i = 0; i < n; ++i) scan.pixels[i] = static_cast<int>(i);
    }
    dropNonFinitePoints(scan, where);
    if (!scan.times.empty()) {
        const double first = *std::min_element(scan.times.begin(), scan.times.end());
        if (first < 0.0) {
            for (double& t : scan.times) t -= first;
            scan.stamp += first;
        }
    }
    if (found) {
        found->time_field = time ? time->field.name : "";
        found->intensity = intensity.has_value();
        found->description =
            fields.names() + " (" + (time ? time->meaning : "no per-point times") + ")";
    }
    return scan;
}

}  // namespace lidarmesh::io_detail
