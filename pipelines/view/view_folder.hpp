#pragma once
// What `lidarmesh view` was pointed at: a run folder (finished or in progress: `lidarmesh run`
// names its files *.partial until the end) or an experiment folder (`lidarmesh experiment`'s
// OUT/NAME/, its runs in <dataset>/<variant>/). Anything else is a ConfigError naming the
// folder and what would be valid.

#include <filesystem>
#include <string>
#include <vector>

namespace lidarmesh::view {

enum class FolderKind { Run, Experiment };

struct ViewFolder {
    FolderKind kind = FolderKind::Run;
    std::filesystem::path root;  // canonical
    // The runs, relative to root ('/' separated, sorted); a run folder: one, "".
    std::vector<std::string> runs;
};

// A folder with poses.txt, poses.txt.partial, run.json or config.yaml.partial (a run that has
// not finished its first frame).
bool isRunFolder(const std::filesystem::path& dir);

// The runs below `dir` (up to three levels down, not following symlinks), relative, sorted.
std::vector<std::string> findRuns(const std::filesystem::path& dir);

ViewFolder discoverViewFolder(const std::string& path);

}  // namespace lidarmesh::view
