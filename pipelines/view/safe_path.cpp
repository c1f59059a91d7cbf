#include "pipelines/view/safe_path.hpp"

#include <system_error>

namespace lidarmesh::view {

namespace fs = std::filesystem;

namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Component-wise: "/a/bc" is not inside "/a/b".
bool isInside(const fs::path& root, const fs::path& path) {
    auto r = root.begin(), p = path.begin();
    for (; r != root.end(); ++r, ++p) {
        if (p == path.end() || *r != *p) return false;
    }
    return true;
}

}  // namespace

std::optional<std::string> percentDecode(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '%') {
            if (i + 2 >= text.size()) return std::nullopt;
            const int hi = hexValue(text[i + 1]), lo = hexValue(text[i + 2]);
            if (hi < 0 || lo < 0) return std::nullopt;
            c = static_cast<char>(hi * 16 + lo);
            i += 2;
        }
        if (c == '\0') return std::nullopt;
        out.push_back(c);
    }
    return out;
}

std::optional<fs::path> resolveInside(const fs::path& root, const std::string& request) {
    // Decoded until nothing changes (bounded): no encoding of ".." gets through.
    std::string decoded = request;
    for (int round = 0; round < 4; ++round) {
        const auto next = percentDecode(decoded);
        if (!next) return std::nullopt;
        if (*next == decoded) break;
        decoded = *next;
        if (round == 3) return std::nullopt;
    }
    if (decoded.empty() || decoded.front() == '/' || decoded.find('\\') != std::string::npos) {
        return std::nullopt;
    }
    fs::path relative;
    std::size_t start = 0;
    while (start <= decoded.size()) {
        std::size_t end = decoded.find('/', start);
        if (end == std::string::npos) end = decoded.size();
        const std::string part = decoded.substr(start, end - start);
        if (part == "..") return std::nullopt;
        if (!part.empty() && part != ".") relative /= part;
        start = end + 1;
    }
    if (relative.empty()) return std::nullopt;
    std::error_code ec;
    const fs::path resolved = fs::canonical(root / relative, ec);
    if (ec || !isInside(root, resolved)) return std::nullopt;
    const auto status = fs::status(resolved, ec);
    if (ec || !(fs::is_regular_file(status) || fs::is_directory(status))) return std::nullopt;
    return resolved;
}

}  // namespace lidarmesh::view
