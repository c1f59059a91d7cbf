#pragma once
// Helpers shared by the io tests: small synthetic scans and files, and one assertion for
// "throws a DataError whose message says this".

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/scan.hpp"

// Requires `expr` to throw lidarmesh::DataError with a message matching `matcher`, e.g.
// Catch::Contains(path) && Catch::Contains("not a multiple of 16").
#define REQUIRE_DATA_ERROR(expr, matcher)              \
    do {                                               \
        REQUIRE_THROWS_AS(expr, lidarmesh::DataError); \
        REQUIRE_THROWS_WITH(expr, matcher);            \
    } while (false)

namespace lidarmesh::test {

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

inline void writeFloats(const std::filesystem::path& path, std::initializer_list<float> values) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    for (const float v : values) out.write(reinterpret_cast<const char*>(&v), sizeof(v));
}

// Copies a folder tree, with files and folders writable (the shared test data is read-only, and
// std::filesystem::copy would carry that over).
inline void copyWritable(const std::filesystem::path& from, const std::filesystem::path& to) {
    namespace fs = std::filesystem;
    for (const auto& entry : fs::recursive_directory_iterator(from)) {
        const fs::path target = to / fs::relative(entry.path(), from);
        if (entry.is_directory()) {
            fs::create_directories(target);
        } else {
            fs::create_directories(target.parent_path());
            fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing);
            fs::permissions(target, fs::perms::owner_write, fs::perm_options::add);
        }
    }
}

// True if `a` and `b` are the same point once stored as float32. (Compared as floats: with
// GCC 12.2 at -O2, (double)(float)x pairs are vectorised into a plain copy, so rounding a
// double through float and back is not reliable in test code.)
inline bool equalAsFloat(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.cast<float>() == b.cast<float>();
}

// `n` points on a helix, with coordinates that are not exact in float32 (so a test can tell
// float from double storage), intensities, and optionally per-point times.
inline Scan helixScan(std::size_t n, bool with_times = false) {
    Scan scan;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 0.1 * static_cast<double>(i);
        scan.points.emplace_back(10.0 * std::cos(a) + 0.1, 10.0 * std::sin(a) - 0.3,
                                 0.01 * static_cast<double>(i) + 1.0 / 3.0);
        scan.intensities.push_back(static_cast<float>(i % 100) / 100.0f);
        if (with_times) scan.times.push_back(0.1 * static_cast<double>(i) / static_cast<double>(n));
    }
    return scan;
}

// A 3x4 row-major pose line of the identity, translated by (x, 0, 0).
inline std::string kittiPoseLine(double x) {
    return "1 0 0 " + std::to_string(x) + " 0 1 0 0 0 0 1 0\n";
}

}  // namespace lidarmesh::test
