#include "pipelines/view/view_folder.hpp"

#include <algorithm>
#include <system_error>

#include "core/error.hpp"

namespace lidarmesh::view {

namespace fs = std::filesystem;

bool isRunFolder(const fs::path& dir) {
    std::error_code ec;
    // config.yaml.partial: a run that has started but not finished its first frame.
    for (const char* name : {"poses.txt", "poses.txt.partial", "run.json", "config.yaml.partial"}) {
        if (fs::is_regular_file(dir / name, ec)) return true;
    }
    return false;
}

namespace {

void collectRuns(const fs::path& root, const fs::path& dir, int depth,
                 std::vector<std::string>& runs) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_symlink(ec) || !it->is_directory(ec)) continue;
        if (isRunFolder(it->path())) {
            runs.push_back(fs::relative(it->path(), root, ec).generic_string());
        } else if (depth > 1) {
            collectRuns(root, it->path(), depth - 1, runs);
        }
    }
}

}  // namespace

std::vector<std::string> findRuns(const fs::path& dir) {
    std::vector<std::string> runs;
    collectRuns(dir, dir, 3, runs);
    std::sort(runs.begin(), runs.end());
    return runs;
}

ViewFolder discoverViewFolder(const std::string& path) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
        throw ConfigError("view: '" + path +
                          "' is not a folder; give a run folder (lidarmesh run -o) or an "
                          "experiment folder (lidarmesh experiment -o)");
    }
    ViewFolder folder;
    folder.root = fs::canonical(path);
    if (isRunFolder(folder.root)) {
        folder.kind = FolderKind::Run;
        folder.runs = {""};
        return folder;
    }
    folder.kind = FolderKind::Experiment;
    folder.runs = findRuns(folder.root);
    if (folder.runs.empty()) {
        throw ConfigError("view: '" + path +
                          "' is neither a run folder (poses.txt, poses.txt.partial or run.json) "
                          "nor an experiment folder (run folders in <dataset>/<variant>/)");
    }
    return folder;
}

}  // namespace lidarmesh::view
