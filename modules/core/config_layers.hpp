#pragma once
// Configuration files that change a few keys of another: a top-level `base: other.yaml`
// (relative to the file) is loaded first and the file's own keys are laid over it, so each
// ablation of a paper is the few lines that differ:
//
//   base: ../puma.yaml
//   registration:
//     association: {type: nearest_neighbor}
//
// Maps merge key by key; anything else replaces. A stage section whose `type` changes
// replaces the base's section whole (its other keys belong to the old type).

#include <string>

#include "core/config_node.hpp"

namespace lidarmesh {

// `over` laid over `base` (neither is modified).
YAML::Node overlay(const YAML::Node& base, const YAML::Node& over);

// The file with its chain of bases resolved (more than 16 nested bases, e.g. a cycle, is a
// ConfigError); `check` is called on each base by itself first, so an error in a base names
// the base's file and line.
template <class Check>
ConfigNode loadLayered(const std::string& file, Check&& check, int depth = 0);

// Non-template part: the file and its base path ("" if none).
ConfigNode loadLayer(const std::string& file, std::string& base_path);

template <class Check>
ConfigNode loadLayered(const std::string& file, Check&& check, int depth) {
    std::string base_path;
    const ConfigNode top = loadLayer(file, base_path);
    if (base_path.empty()) return top;
    if (depth >= 16) top["base"].fail("more than 16 nested bases (a cycle?)");
    const ConfigNode base = loadLayered(base_path, check, depth + 1);
    check(base);
    YAML::Node own = YAML::Clone(top.yaml());
    own.remove("base");
    return ConfigNode(overlay(base.yaml(), own), file + " (over " + base_path + ")", "", 1);
}

}  // namespace lidarmesh
