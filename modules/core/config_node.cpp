#include "core/config_node.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/utf8.hpp"

namespace lidarmesh {

namespace {
int lineOf(const YAML::Node& node, int fallback) {
    if (!node.IsDefined()) return fallback;
    const YAML::Mark mark = node.Mark();
    return mark.line >= 0 ? mark.line + 1 : fallback;
}

// yaml-cpp shares an aliased node (*name) with its anchor (&name); whatever walks or copies the
// tree (overlay, Clone, the emitter) expands it, so a few lines of nested aliases ("billion
// laughs") would become billions of nodes. A configuration is a few hundred nodes. Counts the
// nodes of the expanded tree, stopping past `limit`. Nodes are counted as they are found, not
// as they are visited, so no more than `limit` are ever held: a sequence that aliases itself
// repeats without end, and counting on visit pushed ten times `limit` nodes first.
std::size_t expandedSize(const YAML::Node& root, std::size_t limit) {
    std::size_t count = 1;
    std::vector<YAML::Node> stack{root};
    auto found = [&](const YAML::Node& node) {
        stack.push_back(node);
        return ++count <= limit;
    };
    while (!stack.empty()) {
        const YAML::Node node = stack.back();
        stack.pop_back();
        if (node.IsSequence()) {
            for (const auto& child : node) {
                if (!found(child)) return count;
            }
        } else if (node.IsMap()) {
            for (const auto& kv : node) {
                if (!found(kv.first) || !found(kv.second)) return count;
            }
        }
    }
    return count;
}
constexpr std::size_t kMaxNodes = 100000;

// YAML is Unicode text; a file with a UTF-16 or UTF-32 byte order mark is left to yaml-cpp,
// which decodes those, and any other must be UTF-8.
void checkUtf8(const std::string& text, const std::string& file) {
    if (text.rfind("\xff\xfe", 0) == 0 || text.rfind("\xfe\xff", 0) == 0 ||
        text.rfind(std::string("\0\0\xfe\xff", 4), 0) == 0) {
        return;
    }
    const auto bad = firstInvalidUtf8(text);
    if (!bad) return;
    const std::size_t newline = text.rfind('\n', *bad);
    const std::size_t line_start = newline == std::string::npos ? 0 : newline + 1;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + *bad, '\n'));
    static const char* kHex = "0123456789ABCDEF";
    const auto b = static_cast<unsigned char>(text[*bad]);
    throw ConfigError(file + ":" + std::to_string(line) + ": byte 0x" + kHex[b >> 4] +
                      kHex[b & 15] + " at column " + std::to_string(*bad - line_start + 1) +
                      " is not UTF-8; a YAML file is UTF-8 text (convert it, e.g. iconv -f "
                      "latin1 -t utf-8)");
}

// YAML limits an implicit key (one not written after "? ") to 1024 characters (YAML 1.2,
// 7.4.2); past it yaml-cpp reports the flow or block around the key instead. The line of the
// first longer word that a ':' ends, and its length.
std::optional<std::pair<int, std::size_t>> overlongKey(const std::string& text) {
    constexpr std::size_t kMaxKey = 1024;
    int line = 1;
    std::size_t word = 0;  // start of the current word
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == ':' && i - word > kMaxKey) return std::make_pair(line, i - word);
        if (c == '\n') ++line;
        if (c == '\n' || c == ' ' || c == '\t' || c == ',' || c == '{' || c == '[' || c == ':') {
            word = i + 1;
        }
    }
    return std::nullopt;
}

// Whether any line holds more than blanks, a comment or a document marker.
bool hasContent(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        if (line.compare(first, 3, "---") == 0 || line.compare(first, 3, "...") == 0) {
            const std::size_t rest = line.find_first_not_of(" \t\r", first + 3);
            if (rest == std::string::npos || line[rest] == '#') continue;
        }
        return true;
    }
    return false;
}
}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& file) {
    checkUtf8(text, file);
    try {
        YAML::Node root = YAML::Load(text);
        if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
        if (expandedSize(root, kMaxNodes) > kMaxNodes) {
            throw ConfigError(file + ": more than " + std::to_string(kMaxNodes) +
                              " YAML nodes once its aliases (*name) are expanded; a configuration "
                              "is a few hundred (nested aliases?)");
        }
        return ConfigNode(root, file, "", lineOf(root, 1));
    } catch (const YAML::Exception& e) {
        if (const auto key = overlongKey(text)) {
            throw ConfigError(file + ":" + std::to_string(key->first) + ": a key of " +
                              std::to_string(key->second) +
                              " characters; YAML allows at most 1024 in a key (yaml-cpp: " + e.msg +
                              ")");
        }
        throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) +
                          ": invalid YAML: " + e.msg);
    }
}

ConfigNode ConfigNode::load(const std::string& file) {
    // A folder opens and reads as empty text, a device (/dev/zero) never ends.
    std::error_code ec;
    if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec)) {
        throw ConfigError(file + ": not a regular file; expected a YAML configuration file");
    }
    std::ifstream in(file);
    if (!in) throw ConfigError(file + ": cannot open the configuration file");
    std::stringstream text;
    text << in.rdbuf();
    // An empty file is most likely the wrong one: running on every default would hide that.
    if (!hasContent(text.str())) {
        throw ConfigError(file +
                          ": holds no configuration (empty, or only comments); write {} to run "
                          "with every default, or start from one, e.g. base: "
                          "configs/frame_to_map.yaml");
    }
    return parse(text.str(), file);
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
    const std::string child_path = path_.empty() ? key : path_ + "." + key;
    // A missing key becomes a valid null node: yaml-cpp's "zombie" nodes throw on most calls.
    if (!node_.IsDefined() || !node_.IsMap()) {
        return ConfigNode(YAML::Node(), file_, child_path, line_);
    }
    // Look the key up without inserting it: a const view of the node.
    const YAML::Node& view = node_;
    const YAML::Node child = view[key];
    if (!child.IsDefined()) return ConfigNode(YAML::Node(), file_, child_path, line_);
    return ConfigNode(child, file_, child_path, lineOf(child, line_));
}

std::string ConfigNode::where() const {
    return file_ + ":" + std::to_string(line_) + ": key '" + (path_.empty() ? "<root>" : path_) +
           "'";
}

void ConfigNode::fail(const std::string& message) const {
    throw ConfigError(where() + ": " + message);
}

}  // namespace lidarmesh
