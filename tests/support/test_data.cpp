#include "support/test_data.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include <catch2/catch.hpp>

namespace lidarmesh::test {

std::optional<std::filesystem::path> sharedData(const std::string& name) {
    const std::filesystem::path p = std::filesystem::path(LIDARMESH_SHARED_DATA) / name;
    if (std::filesystem::exists(p)) return p;
    WARN("skipped: test data " << p.string()
                               << " not found (it ships beside the repository, not in it)");
    return std::nullopt;
}

namespace {

// The scratch folders this process made, removed when it exits (ctest runs each test case in
// a process of its own): left behind, one run of the suite left 2 GB in the temp folder.
// LIDARMESH_KEEP_SCRATCH=1 keeps them, to look at what a failing test wrote.
struct ScratchFolders {
    std::vector<std::filesystem::path> made;
    ~ScratchFolders() {
        const char* keep = std::getenv("LIDARMESH_KEEP_SCRATCH");
        if (keep && std::string(keep) == "1") return;
        for (const auto& dir : made) {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    }
};

ScratchFolders& scratchFolders() {
    static ScratchFolders folders;
    return folders;
}

}  // namespace

std::filesystem::path scratchDir(const std::string& tag) {
    // The process id keeps test cases that ctest runs in parallel out of each other's way.
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lidarmesh_test_" + tag + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto& made = scratchFolders().made;
    if (std::find(made.begin(), made.end(), dir) == made.end()) made.push_back(dir);
    return dir;
}

int runCli(const std::string& args, std::string* output) {
    const std::string cmd = std::string(LIDARMESH_CLI) + " " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return -1;
    std::array<char, 4096> buf{};
    std::string out;
    while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    const int status = pclose(pipe);
    if (output) *output = out;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string shippedConfig(const std::string& name) {
    return std::string(LIDARMESH_SOURCE_DIR) + "/configs/" + name;
}

std::map<std::string, std::string> readTree(const std::filesystem::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
        if (!e.is_regular_file()) continue;
        std::ifstream in(e.path(), std::ios::binary);
        files[std::filesystem::relative(e.path(), root).string()] =
            std::string(std::istreambuf_iterator<char>(in), {});
    }
    return files;
}

}  // namespace lidarmesh::test
