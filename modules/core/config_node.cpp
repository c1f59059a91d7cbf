#include "core/config_node.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace lidarmesh {

namespace {
int lineOf(const YAML::Node& node, int fallback) {
    if (!node.IsDefined()) return fallback;
    const YAML::Mark mark = node.Mark();
    return mark.line >= 0 ? mark.line + 1 : fallback;
}
}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& file) {
    try {
        YAML::Node root = YAML::Load(text);
        if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
        return ConfigNode(root, file, "", lineOf(root, 1));
    } catch (const YAML::Exception& e) {
        throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) +
                          ": invalid YAML: " + e.msg);
    }
}

ConfigNode ConfigNode::load(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw ConfigError(file + ": cannot open the configuration file");
    std::stringstream text;
    text << in.rdbuf();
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
