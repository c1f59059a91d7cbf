#include "io/detail/ply_header.hpp"

#include <cstdint>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/detail/binary.hpp"

namespace lidarmesh::io_detail {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw DataError(path + ": " + what);
}

// The type names of the 1994 spec and the sized aliases most writers use today.
PlyType parseType(const std::string& path, const std::string& where, const std::string& name) {
    static const std::map<std::string, PlyType> kTypes = {
        {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
        {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
        {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
        {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64}};
    const auto it = kTypes.find(name);
    if (it == kTypes.end()) {
        fail(path, where + "unknown property type '" + name +
                       "'; valid types: char uchar short ushort int uint float double, or int8 "
                       "uint8 int16 uint16 int32 uint32 float32 float64");
    }
    return it->second;
}

}  // namespace

PlyHeader parsePlyHeader(const std::string& path, const std::string& bytes) {
    PlyHeader header;
    bool have_format = false;
    // The property names of the current element: a set, so that a header of millions of
    // properties is refused or read in linear time, not searched once per property.
    std::set<std::string> names;
    std::size_t pos = 0;
    for (int number = 1;; ++number) {
        const std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos) {
            fail(path, number == 1 ? "not a PLY file (no header)"
                                   : "the header has no 'end_header' line; the file is "
                                     "truncated or not a PLY file");
        }
        std::string line = bytes.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = end + 1;
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        const std::string where = "header line " + std::to_string(number) + ": ";
        if (number == 1) {
            if (keyword != "ply") {
                fail(path, "not a PLY file (the first line is '" + line.substr(0, 40) +
                               "', expected 'ply')");
            }
        } else if (keyword == "end_header") {
            break;
        } else if (keyword.empty() || keyword == "comment" || keyword == "obj_info") {
            continue;
        } else if (keyword == "format") {
            std::string format;
            words >> format;
            if (format == "ascii") {
                header.format = PlyFormat::Ascii;
            } else if (format == "binary_little_endian") {
                header.format = PlyFormat::BinaryLittleEndian;
            } else if (format == "binary_big_endian") {
                header.format = PlyFormat::BinaryBigEndian;
            } else {
                fail(path, where + "unknown format '" + format +
                               "'; valid: ascii, binary_little_endian, binary_big_endian");
            }
            have_format = true;
        } else if (keyword == "element") {
            PlyElement element;
            long long count = -1;
            words >> element.name >> count;
            if (element.name.empty() || !words || count < 0) {
                fail(path, where + "expected 'element <name> <count>', got '" + line + "'");
            }
            element.count = static_cast<std::size_t>(count);
            header.elements.push_back(std::move(element));
            names.clear();
        } else if (keyword == "property") {
            if (header.elements.empty()) fail(path, where + "a property before any element");
            PlyProperty property;
            std::string type;
            words >> type;
            if (type == "list") {
                std::string count_type, item_type;
                words >> count_type >> item_type >> property.name;
                property.is_list = true;
                property.count_type = parseType(path, where, count_type);
                property.type = parseType(path, where, item_type);
            } else {
                property.type = parseType(path, where, type);
                words >> property.name;
            }
            if (property.name.empty()) {
                fail(path, where +
                               "expected 'property <type> <name>' or 'property list "
                               "<count type> <item type> <name>', got '" +
                               line + "'");
            }
            if (!names.insert(property.name).second) {
                fail(path, where + "property '" + property.name + "' appears twice in '" +
                               header.elements.back().name + "'");
            }
            header.elements.back().properties.push_back(std::move(property));
        } else {
            fail(path, where + "unknown keyword '" + keyword +
                           "'; valid: format, element, property, comment, obj_info, end_header");
        }
    }
    if (!have_format) fail(path, "the header has no 'format' line");
    header.body_offset = pos;
    return header;
}

std::size_t plySizeOf(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8:
            return 1;
        case PlyType::Int16:
        case PlyType::UInt16:
            return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32:
            return 4;
        case PlyType::Float64:
            return 8;
    }
    return 0;
}

double plyDecode(PlyType type, const char* bytes) {
    switch (type) {
        case PlyType::Int8:
            return loadLittleEndian<std::int8_t>(bytes);
        case PlyType::UInt8:
            return loadLittleEndian<std::uint8_t>(bytes);
        case PlyType::Int16:
            return loadLittleEndian<std::int16_t>(bytes);
        case PlyType::UInt16:
            return loadLittleEndian<std::uint16_t>(bytes);
        case PlyType::Int32:
            return loadLittleEndian<std::int32_t>(bytes);
        case PlyType::UInt32:
            return loadLittleEndian<std::uint32_t>(bytes);
        case PlyType::Float32:
            return loadLittleEndian<float>(bytes);
        case PlyType::Float64:
            return loadLittleEndian<double>(bytes);
    }
    return 0.0;
}

}  // namespace lidarmesh::io_detail
