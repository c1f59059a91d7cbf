#include "io/detail/files.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace lidarmesh::io_detail {

namespace fs = std::filesystem;

std::string readFileBytes(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw DataError(path + ": file not found");
    if (!fs::is_regular_file(path, ec)) throw DataError(path + ": not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path + ": cannot open the file for reading");
    std::string bytes(static_cast<std::size_t>(fs::file_size(path, ec)), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::size_t>(in.gcount()) != bytes.size()) {
        throw DataError(path + ": read error after " +
                        withThousands(static_cast<std::size_t>(in.gcount())) + " of " +
                        withThousands(bytes.size()) + " bytes");
    }
    return bytes;
}

std::string withThousands(std::size_t n) {
    std::string digits = std::to_string(n);
    for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(at, ",");
    return digits;
}

std::string extensionOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

template <class T>
std::vector<T> readRawArray(const std::string& path, std::size_t per_record,
                            const std::string& layout) {
    return parseRawArray<T>(readFileBytes(path), path, per_record, layout);
}

template <class T>
std::vector<T> parseRawArray(const std::string& bytes, const std::string& path,
                             std::size_t per_record, const std::string& layout) {
    const std::size_t record = per_record * sizeof(T);
    if (bytes.size() % record != 0) {
        throw DataError(path + ": " + withThousands(bytes.size()) + " bytes is not a multiple of " +
                        std::to_string(record) + " (" + layout +
                        "); the file is truncated or not in this format");
    }
    std::vector<T> values(bytes.size() / sizeof(T));
    // An empty file: no copy (memcpy from or to the null data() of empty buffers is undefined).
    if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
    return values;
}

template std::vector<float> readRawArray(const std::string&, std::size_t, const std::string&);
template std::vector<std::int32_t> readRawArray(const std::string&, std::size_t,
                                                const std::string&);
template std::vector<float> parseRawArray(const std::string&, const std::string&, std::size_t,
                                          const std::string&);
template std::vector<std::int32_t> parseRawArray(const std::string&, const std::string&,
                                                 std::size_t, const std::string&);

void createDirectories(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw DataError(dir + ": cannot create the folder: " + ec.message());
}

void removeIfExists(const std::string& path) {
    std::error_code ec;
    fs::remove(path, ec);
    if (ec) throw DataError(path + ": cannot remove the stale file: " + ec.message());
}

void requireOnePerPoint(const std::string& path, std::size_t values, std::size_t points,
                        const std::string& scan_path) {
    if (values == points) return;
    throw DataError(path + ": " + withThousands(values) + " values, but " + scan_path + " has " +
                    withThousands(points) + " points; expected one value per point");
}

}  // namespace lidarmesh::io_detail
