#pragma once
// The --json files of the CLI's commands: pretty-printed, written atomically (io/atomic_file.hpp),
// so an interrupted command never leaves half a file where an earlier one was.

#include <string>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"

namespace lidarmesh::cli {

inline void writeJson(const std::string& path, const nlohmann::json& j) {
    AtomicFile f(path);
    f.stream() << j.dump(2) << "\n";
    f.commit();
}

}  // namespace lidarmesh::cli
