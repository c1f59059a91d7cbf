// The fuzz targets as regression tests in the normal build (no clang needed):
//   fuzz_<name> --valid DIR... --error DIR...
// feeds every file of the --valid folders (the seed corpus) and of the --error folders (inputs
// of crashes found and fixed) to fuzzOne(). A seed must parse; a regression input must give a
// lidarmesh::Error (ConfigError or DataError). Any other exception, or the other outcome, fails.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "support/fuzz_target.hpp"

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// True when the outcome is the expected one; prints a line for each file.
bool replay(const fs::path& file, bool expect_error) {
    std::string outcome;
    bool typed_error = false;
    try {
        lidarmesh::fuzz::fuzzOne(readAll(file));
        outcome = "parsed";
    } catch (const lidarmesh::Error& e) {
        typed_error = true;
        outcome = std::string("typed error: ") + e.what();
    } catch (const std::exception& e) {
        std::printf("FAIL %s: untyped exception: %s\n", file.c_str(), e.what());
        return false;
    }
    if (outcome.size() > 300) outcome = outcome.substr(0, 300) + "...";
    const bool ok = typed_error == expect_error;
    std::printf("%s %s: %s (expected %s)\n", ok ? "ok  " : "FAIL", file.c_str(), outcome.c_str(),
                expect_error ? "a typed error" : "to parse");
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    bool expect_error = false;
    int files = 0, failed = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--valid" || arg == "--error") {
            expect_error = arg == "--error";
            continue;
        }
        if (!fs::is_directory(arg)) continue;  // no regressions yet for this target
        std::vector<fs::path> inputs;
        for (const auto& entry : fs::directory_iterator(arg)) {
            if (entry.is_regular_file()) inputs.push_back(entry.path());
        }
        std::sort(inputs.begin(), inputs.end());
        for (const auto& p : inputs) {
            ++files;
            if (!replay(p, expect_error)) ++failed;
        }
    }
    std::printf("%d of %d inputs as expected\n", files - failed, files);
    return failed == 0 && files > 0 ? 0 : 1;
}
