#pragma once
// A YAML node that remembers where it came from (file, dotted key path, line), so every
// configuration error can say exactly which key of which file is wrong.

#include <string>

#include <yaml-cpp/yaml.h>

namespace lidarmesh {

class ConfigNode {
public:
    ConfigNode() = default;
    ConfigNode(YAML::Node node, std::string file, std::string path, int line);

    // Parse YAML text or a file; a syntax error is a ConfigError naming the file and line.
    static ConfigNode parse(const std::string& text, const std::string& file = "<string>");
    static ConfigNode load(const std::string& file);

    const YAML::Node& yaml() const { return node_; }
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    int line() const { return line_; }  // 1-based; the parent's line for a missing key
    bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
    bool isMap() const { return node_.IsDefined() && node_.IsMap(); }

    // The child at `key` (possibly undefined); its path is "path.key".
    ConfigNode operator[](const std::string& key) const;
    // "file:line: key 'path'"
    std::string where() const;
    [[noreturn]] void fail(const std::string& message) const;

private:
    YAML::Node node_;
    std::string file_ = "<config>";
    std::string path_;
    int line_ = 0;
};

}  // namespace lidarmesh
