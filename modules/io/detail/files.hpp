#pragma once
// Small file-level helpers shared by the readers: whole-file reads with one clear error, raw
// little-endian arrays, and numbers in messages.

#include <cstddef>
#include <string>
#include <vector>

#include "io/detail/binary.hpp"

namespace lidarmesh::io_detail {

// The bytes of a file; DataError naming it if it is missing, not a regular file or unreadable.
std::string readFileBytes(const std::string& path);

// 1994690 -> "1,994,690", so byte counts in messages can be read at a glance.
std::string withThousands(std::size_t n);

// Lower-case extension with the dot (".bin"), or "" if there is none.
std::string extensionOf(const std::string& path);

// A file that is a raw array of `T`, `per_record` values per record, e.g. KITTI's
// x y z reflectance float32: readRawArray<float>(path, 4, "x, y, z, reflectance float32").
// A size that is not a whole number of records is a DataError quoting `layout`.
template <class T>
std::vector<T> readRawArray(const std::string& path, std::size_t per_record,
                            const std::string& layout);
// The same for the bytes of a file; `path` names it in messages.
template <class T>
std::vector<T> parseRawArray(const std::string& bytes, const std::string& path,
                             std::size_t per_record, const std::string& layout);

// std::filesystem operations for writers, as DataError naming the path on failure.
void createDirectories(const std::string& dir);
void removeIfExists(const std::string& path);

// Throws DataError if an array read beside a scan does not have one value per point.
void requireOnePerPoint(const std::string& path, std::size_t values, std::size_t points,
                        const std::string& scan_path);

}  // namespace lidarmesh::io_detail
