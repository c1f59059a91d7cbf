#include "io/detail/ply_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/error.hpp"
#include "io/detail/binary.hpp"
#include "io/detail/files.hpp"

namespace lidarmesh::io_detail {

namespace {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::size_t body_offset = 0;  // first byte after "end_header\n"
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw DataError(path + ": " + what);
}

std::size_t sizeOf(PlyType type) {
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

// The type names of the 1994 spec and the sized aliases most writers use today.
PlyType parseType(const std::string& path, const std::string& where, const std::string& name) {
    static const std::map<std::string, PlyType> kTypes = {
        {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
        {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
        {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
        {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64}};
    const auto it = kTypes.find(name);
    if (it == kTypes.end()) {
        fail(path, where + "unknown property type '" + name +
                       "'; valid types: char uchar short ushort int uint float double, or int8 "
                       "uint8 int16 uint16 int32 uint32 float32 float64");
    }
    return it->second;
}

PlyHeader parseHeader(const std::string& path, const std::string& bytes) {
    PlyHeader header;
    bool have_format = false;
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
                fail(path, where + "expected 'property <type> <name>' or 'property list "
                                   "<count type> <item type> <name>', got '" + line + "'");
            }
            auto& properties = header.elements.back().properties;
            for (const auto& p : properties) {
                if (p.name == property.name) {
                    fail(path, where + "property '" + property.name + "' appears twice in '" +
                                   header.elements.back().name + "'");
                }
            }
            properties.push_back(std::move(property));
        } else {
            fail(path, where + "unknown keyword '" + keyword +
                           "'; valid: format, element, property, comment, obj_info, end_header");
        }
    }
    if (!have_format) fail(path, "the header has no 'format' line");
    header.body_offset = pos;
    return header;
}

double decode(PlyType type, const char* bytes) {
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

class BinaryCursor {
public:
    BinaryCursor(const std::string& bytes, std::size_t at, bool swap)
        : bytes_(bytes), at_(at), swap_(swap) {}
    // False at the end of the data.
    bool next(PlyType type, double& value) {
        const std::size_t n = sizeOf(type);
        if (at_ + n > bytes_.size()) return false;
        char buf[8];
        std::copy_n(bytes_.data() + at_, n, buf);
        if (swap_) std::reverse(buf, buf + n);
        at_ += n;
        value = decode(type, buf);
        return true;
    }

private:
    const std::string& bytes_;
    std::size_t at_;
    bool swap_;
};

class AsciiCursor {
public:
    AsciiCursor(const std::string& path, const std::string& bytes, std::size_t at, int line)
        : path_(path), bytes_(bytes), at_(at), line_(line) {}
    // False at the end of the data; a token that is not a number is a DataError.
    bool next(PlyType /*type*/, double& value) {
        while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
            if (bytes_[at_++] == '\n') ++line_;
        }
        if (at_ == bytes_.size()) return false;
        std::size_t end = at_;
        while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) {
            ++end;
        }
        const auto [ptr, ec] = std::from_chars(bytes_.data() + at_, bytes_.data() + end, value);
        if (ec != std::errc() || ptr != bytes_.data() + end) {
            fail(path_ + ":" + std::to_string(line_),
                 "'" + bytes_.substr(at_, std::min<std::size_t>(end - at_, 40)) +
                     "' is not a number");
        }
        at_ = end;
        return true;
    }

private:
    const std::string& path_;
    const std::string& bytes_;
    std::size_t at_;
    int line_;
};

[[noreturn]] void truncated(const std::string& path, const PlyElement& element, std::size_t i) {
    fail(path, "the file ends inside element '" + element.name + "' (item " + std::to_string(i) +
                   " of " + withThousands(element.count) + "); it is truncated");
}

template <class Cursor>
void readElement(const std::string& path, Cursor& cursor, PlyElement& element) {
    const std::size_t n_props = element.properties.size();
    std::vector<std::vector<double>*> columns(n_props, nullptr);
    std::vector<PlyList*> lists(n_props, nullptr);
    for (std::size_t k = 0; k < n_props; ++k) {
        const PlyProperty& p = element.properties[k];
        if (p.is_list) {
            lists[k] = &element.lists[p.name];
            lists[k]->offsets.reserve(element.count + 1);
            lists[k]->offsets.push_back(0);
        } else {
            columns[k] = &element.scalars[p.name];
            columns[k]->reserve(element.count);
        }
    }
    double value = 0.0;
    for (std::size_t i = 0; i < element.count; ++i) {
        for (std::size_t k = 0; k < n_props; ++k) {
            const PlyProperty& p = element.properties[k];
            if (!p.is_list) {
                if (!cursor.next(p.type, value)) truncated(path, element, i);
                columns[k]->push_back(value);
                continue;
            }
            double length = 0.0;
            if (!cursor.next(p.count_type, length)) truncated(path, element, i);
            if (length < 0.0 || length != std::floor(length)) {
                fail(path, "element '" + element.name + "' item " + std::to_string(i) +
                               ": invalid list length for '" + p.name + "'");
            }
            for (double j = 0; j < length; ++j) {
                if (!cursor.next(p.type, value)) truncated(path, element, i);
                lists[k]->values.push_back(value);
            }
            lists[k]->offsets.push_back(lists[k]->values.size());
        }
    }
}

template <class Cursor>
void readBody(const std::string& path, std::size_t body_bytes, Cursor& cursor,
              std::vector<PlyElement>& elements) {
    for (PlyElement& element : elements) {
        if (element.properties.empty()) continue;
        // Every item takes at least one byte, so a larger count can only be a bad header; this
        // check also keeps the reserve() in readElement bounded by the file size.
        if (element.count > body_bytes) {
            fail(path, "the header declares " + withThousands(element.count) + " '" +
                           element.name + "' items but only " + withThousands(body_bytes) +
                           " bytes follow it; the file is truncated");
        }
        readElement(path, cursor, element);
    }
}

}  // namespace

const PlyElement* PlyData::find(const std::string& name) const {
    for (const auto& e : elements) {
        if (e.name == name) return &e;
    }
    return nullptr;
}

PlyData readPlyData(const std::string& path) {
    const std::string bytes = readFileBytes(path);
    PlyHeader header = parseHeader(path, bytes);
    const std::size_t body_bytes = bytes.size() - header.body_offset;
    if (header.format == PlyFormat::Ascii) {
        const auto header_lines = std::count(bytes.begin(), bytes.begin() + header.body_offset, '\n');
        AsciiCursor cursor(path, bytes, header.body_offset, static_cast<int>(header_lines) + 1);
        readBody(path, body_bytes, cursor, header.elements);
    } else {
        BinaryCursor cursor(bytes, header.body_offset,
                            header.format == PlyFormat::BinaryBigEndian);
        readBody(path, body_bytes, cursor, header.elements);
    }
    return PlyData{std::move(header.elements)};
}

}  // namespace lidarmesh::io_detail
