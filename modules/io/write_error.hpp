#pragma once
// The one line a failed write becomes: the file, the system's reason and what to do about it.
// A full disk (ENOSPC), the file size limit (EFBIG, `ulimit -f`) and a read-only or protected
// folder each say so, rather than a generic "write failed".

#include <string>

namespace lidarmesh {

// DataError text "path: cannot <what>: <strerror(err)> (<hint>)"; `err` 0 when unknown.
std::string writeErrorMessage(const std::string& path, const std::string& what, int err);

}  // namespace lidarmesh
