#pragma once
// The one door from a URL to a file: `lidarmesh view` serves only files under the folder it
// was given. A request path is percent-decoded (again: the HTTP layer has decoded it once, so
// "%252e%252e" must not become ".." after it), split on '/', and refused if any part is "..",
// if it is absolute, if it holds a NUL or a backslash, or if the file it names, with every
// symlink resolved, is not inside the folder (a symlink out of the folder is refused, one
// inside it is followed).

#include <filesystem>
#include <optional>
#include <string>

namespace lidarmesh::view {

// "%2e%2e" -> ".."; nullopt for a malformed escape ("%", "%zz") or a decoded NUL.
std::optional<std::string> percentDecode(const std::string& text);

// The existing regular file or folder under `root` (canonical) that `request` (relative, '/'
// separated, as in a URL) names, canonical; nullopt if it is refused or does not exist.
std::optional<std::filesystem::path> resolveInside(const std::filesystem::path& root,
                                                   const std::string& request);

}  // namespace lidarmesh::view
