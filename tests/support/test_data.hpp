#pragma once
// Where the tests find data: the real KITTI frames in ../shared/data (absent from a user's
// clone: tests that need them report "skipped" and pass), and a scratch folder per test.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace lidarmesh::test {

// ../shared/data/<name>, or nullopt after a WARN saying the test is skipped.
std::optional<std::filesystem::path> sharedData(const std::string& name);

// A fresh empty folder under the system temp dir, named after `tag` and the process; removed
// when the process exits, unless LIDARMESH_KEEP_SCRATCH=1.
std::filesystem::path scratchDir(const std::string& tag);

// Runs the lidarmesh CLI with `args`, returns its exit code; stdout+stderr go to `output`.
int runCli(const std::string& args, std::string* output = nullptr);

// Every file under `root`, by path relative to it, with its bytes.
std::map<std::string, std::string> readTree(const std::filesystem::path& root);

// The path of configs/<name> in the source tree.
std::string shippedConfig(const std::string& name);

}  // namespace lidarmesh::test
