#pragma once
// The header of a PLY file (Turk, "The PLY Polygon File Format", 1994): "ply", a format line,
// then "element <name> <count>" lines each followed by its "property" lines, up to
// "end_header".

#include <cstddef>
#include <string>
#include <vector>

#include "io/detail/ply_reader.hpp"

namespace lidarmesh::io_detail {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;  // with their properties, no values yet
    std::size_t body_offset = 0;       // first byte after "end_header\n"
};

// Bytes of one binary value of `type`.
std::size_t plySizeOf(PlyType type);
// The value of `type` whose little-endian bytes start at `bytes`, as a double (exact for every
// PLY scalar type).
double plyDecode(PlyType type, const char* bytes);

// The header at the start of `bytes` (the whole file). DataError naming `path` and the header
// line for an unknown keyword, format or type, a malformed line, or a missing end_header.
PlyHeader parsePlyHeader(const std::string& path, const std::string& bytes);

}  // namespace lidarmesh::io_detail
