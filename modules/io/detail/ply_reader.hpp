#pragma once
// A small reader for the PLY format (Turk, "The PLY Polygon File Format", 1994): ASCII,
// binary_little_endian and binary_big_endian bodies, every scalar type, list properties.
// Values are held as double, which is exact for every PLY scalar type.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace lidarmesh::io_detail {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;  // for a list: the type of its items
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;
};

// A list property of `count` items, stored flat: item i is values[offsets[i] .. offsets[i+1]).
struct PlyList {
    std::vector<std::size_t> offsets;
    std::vector<double> values;
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
    std::map<std::string, std::vector<double>> scalars;  // one column per scalar property
    std::map<std::string, PlyList> lists;

    bool has(const std::string& property) const { return scalars.count(property) > 0; }
};

struct PlyData {
    std::vector<PlyElement> elements;
    // The element called `name`, or nullptr.
    const PlyElement* find(const std::string& name) const;
};

// Reads a whole PLY file. A bad header, an unknown type or format, or a body that ends early
// is a DataError naming the file and what was expected.
PlyData readPlyData(const std::string& path);
// The same for the bytes of a PLY file; `path` names it in messages.
PlyData parsePlyData(const std::string& bytes, const std::string& path);

}  // namespace lidarmesh::io_detail
