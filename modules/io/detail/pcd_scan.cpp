// PCD scans through PCL. Read as the untyped pcl::PCLPointCloud2 rather than a
// pcl::PointCloud<PointXYZI>, so that any field type (float32 or float64 coordinates, integer
// intensities) and any subset of the optional fields is read without a conversion warning.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "core/error.hpp"
#include "io/detail/files.hpp"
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

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw DataError(path + ": " + what);
}

constexpr std::size_t kMaxPcdFields = 1024;

// One non-negative integer below 2^32 (PCL keeps WIDTH, HEIGHT, POINTS, COUNT as uint32).
std::optional<std::uint64_t> count(const std::string& word) {
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || ptr != word.data() + word.size() || v > UINT32_MAX) {
        return std::nullopt;
    }
    return v;
}

// PCL 1.13 crashes instead of failing on some malformed headers (no FIELDS, e.g. an empty or
// non-PCD file: PCL issue #5854, fixed in 1.14; no VERSION line, which PCL reads as v0.6 and
// then dereferences null; no WIDTH line), and allocates the points a
// header declares before reading them, so the header is checked here first against the PCD
// v0.7 format and the size of the file. Returns the number of points it declares.
std::size_t checkPcdHeader(const std::string& path) {
    const std::string bytes = readFileBytes(path);
    std::vector<std::string> fields, sizes, types, counts;
    std::optional<std::uint64_t> width, height, points;
    std::string version;
    bool viewpoint = false;
    std::size_t pos = 0;
    for (int number = 1; pos < bytes.size(); ++number) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos) end = bytes.size();
        const std::string text = bytes.substr(pos, end - pos);
        pos = end + 1;
        // PCL reads the header as C strings: a NUL or control byte makes it see other numbers
        // than these checks would (a fuzzed VIEWPOINT with NULs made it dereference null).
        for (const char c : text) {
            const auto b = static_cast<unsigned char>(c);
            if ((b < 0x20 && c != '\t' && c != '\r') || b >= 0x7f) {
                fail(path, "PCD header line " + std::to_string(number) + " has byte " +
                               std::to_string(b) + ", not printable ASCII; a PCD header is text");
            }
        }
        std::istringstream line(text);
        std::string key, word;
        line >> key;
        if (key.empty() || key[0] == '#') continue;
        std::vector<std::string> words;
        while (line >> word) words.push_back(word);
        const std::string where = "PCD header line " + std::to_string(number) + ": ";
        if (key == "VIEWPOINT") {
            viewpoint = words.size() == 7;
        } else if (key == "VERSION") {
            version = words.empty() ? "" : words[0];
        } else if (key == "FIELDS" || key == "COLUMNS") {
            fields = words;
        } else if (key == "SIZE") {
            sizes = words;
        } else if (key == "TYPE") {
            types = words;
        } else if (key == "COUNT") {
            counts = words;
        } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
            const auto v = words.size() == 1 ? count(words[0]) : std::nullopt;
            if (!v) fail(path, where + key + " expects one integer 0 .. 4294967295");
            (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = v;
        } else if (key == "DATA") {
            const std::string format = words.empty() ? "" : words[0];
            if (format != "ascii" && format != "binary" && format != "binary_compressed") {
                fail(path,
                     where + "DATA '" + format + "'; valid: ascii, binary, binary_compressed");
            }
            if (version != "0.7" && version != ".7") {
                fail(path, version.empty() ? "the PCD header has no VERSION line; expected "
                                             "'VERSION 0.7' (PCD v0.7, the format PCL writes)"
                                           : "PCD VERSION '" + version +
                                                 "'; valid: 0.7 (PCD v0.7, the format PCL writes)");
            }
            if (fields.empty()) fail(path, "the PCD header has no FIELDS line");
            // PCL's reader takes time quadratic in the number of fields (2 million of them
            // ran for minutes); a real scan has a few dozen at most.
            if (fields.size() > kMaxPcdFields) {
                fail(path, "the PCD header has " + withThousands(fields.size()) +
                               " FIELDS; lidarmesh reads at most " + withThousands(kMaxPcdFields) +
                               " (use COUNT for a long field)");
            }
            if (sizes.size() != fields.size() || types.size() != fields.size() ||
                (!counts.empty() && counts.size() != fields.size())) {
                fail(path, "the PCD header has " + std::to_string(fields.size()) + " FIELDS but " +
                               std::to_string(sizes.size()) + " SIZE, " +
                               std::to_string(types.size()) + " TYPE and " +
                               std::to_string(counts.size()) +
                               " COUNT entries; expected one each per field");
            }
            std::uint64_t values = 0, point_bytes = 0;
            for (std::size_t i = 0; i < fields.size(); ++i) {
                const std::string& t = types[i];
                const std::string& z = sizes[i];
                const bool ok = (t == "F" && (z == "4" || z == "8")) ||
                                ((t == "I" || t == "U") && (z == "1" || z == "2" || z == "4"));
                const auto n = counts.empty() ? std::optional<std::uint64_t>(1) : count(counts[i]);
                if (!ok || !n || *n == 0 || *n > (1u << 20)) {
                    fail(path, "PCD field '" + fields[i] + "': SIZE " + z + ", TYPE " + t +
                                   ", COUNT " + (counts.empty() ? "1" : counts[i]) +
                                   "; valid: TYPE F with SIZE 4 or 8, TYPE I or U with SIZE 1, "
                                   "2 or 4, COUNT 1 .. 1048576");
                }
                values += *n;
                point_bytes += *n * std::stoull(z);
            }
            if (!width) fail(path, "the PCD header has no WIDTH line");
            const std::uint64_t n = *width * height.value_or(1);
            if (points && *points != n) {
                fail(path, "the PCD header's POINTS " + std::to_string(*points) +
                               " is not WIDTH x HEIGHT = " + std::to_string(n));
            }
            // The fewest bytes the points take: ASCII, a character and a separator a value;
            // binary, the point size; compressed, LZF expands a byte at most about 100 times.
            const std::uint64_t left = bytes.size() - std::min(pos, bytes.size());
            const std::uint64_t room = format == "ascii"    ? (left + 1) / (2 * values)
                                       : format == "binary" ? left / point_bytes
                                                            : (100 * left + 1024) / point_bytes;
            if (n > room) {
                fail(path, "the PCD header declares " + withThousands(n) + " points but the " +
                               withThousands(left) + " bytes of " + format +
                               " data after it hold at most " + withThousands(room) +
                               "; the file is truncated or its header is wrong");
            }
            // PCL takes a header without it for PCD v0.6, and then dereferences null.
            if (!viewpoint) {
                fail(path,
                     "the PCD header has no VIEWPOINT line of 7 numbers (tx ty tz qw qx qy qz, "
                     "e.g. 'VIEWPOINT 0 0 0 1 0 0 0'), which PCD v0.7 requires");
            }
            return n;
        }
    }
    fail(path,
         "not a PCD file (no DATA line; a PCD header has VERSION, FIELDS, SIZE, TYPE, COUNT, "
         "WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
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
