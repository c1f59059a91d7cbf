#include "support/fuzz_files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace lidarmesh::fuzz {

namespace fs = std::filesystem;

namespace {
constexpr const char* kNames[] = {"a.yaml", "b.yaml", "c.yaml", "d.yaml"};
constexpr std::size_t kMaxFiles = sizeof(kNames) / sizeof(kNames[0]);

struct Scratch {
    std::string dir;
    Scratch() {
        const fs::path root = fs::is_directory("/dev/shm") ? "/dev/shm" : fs::temp_directory_path();
        std::string pattern = (root / "lidarmesh_fuzz_XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make " + pattern);
        dir = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};
}  // namespace

const std::string& scratchDir() {
    static const Scratch scratch;
    return scratch.dir;
}

std::string writeFile(const std::string& name, const std::string& bytes) {
    const std::string path = (fs::path(scratchDir()) / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
    return path;
}

std::vector<std::string> writeFiles(const std::string& bytes) {
    std::vector<std::string> parts(1);
    std::size_t at = 0;
    while (at <= bytes.size()) {
        std::size_t end = bytes.find('\n', at);
        if (end == std::string::npos) end = bytes.size();
        const std::string_view line(bytes.data() + at, end - at);
        if (line == "%%" && parts.size() < kMaxFiles) {
            parts.emplace_back();
        } else {
            parts.back().append(line);
            if (end < bytes.size()) parts.back().push_back('\n');
        }
        at = end + 1;
    }
    std::vector<std::string> paths;
    for (std::size_t i = 0; i < kMaxFiles; ++i) {
        if (i < parts.size()) {
            paths.push_back(writeFile(kNames[i], parts[i]));
        } else {
            std::error_code ec;
            fs::remove(fs::path(scratchDir()) / kNames[i], ec);
        }
    }
    return paths;
}

}  // namespace lidarmesh::fuzz
