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
#include <vector>

#include "core/config_node.hpp"

namespace lidarmesh {

// `over` laid over `base` (neither is modified).
YAML::Node overlay(const YAML::Node& base, const YAML::Node& over);

// The file with its chain of bases resolved (a cycle of bases, or more than 16 nested ones, is
// a ConfigError); `check` is called on each base by itself first, so an error in a base names
// the base's file and line. `chain`: the files that include this one (for the cycle check).
template <class Check>
ConfigNode loadLayered(const std::string& file, Check&& check, std::vector<std::string> chain = {});

// Non-template part: the file and its base path ("" if none).
ConfigNode loadLayer(const std::string& file, std::string& base_path);
// Adds `file` to `chain`; ConfigError at `base` naming the cycle if it is in it already, or
// if the chain is longer than 16.
void extendBaseChain(std::vector<std::string>& chain, const std::string& file,
                     const ConfigNode& base);

template <class Check>
ConfigNode loadLayered(const std::string& file, Check&& check, std::vector<std::string> chain) {
    std::string base_path;
    const ConfigNode top = loadLayer(file, base_path);
    if (base_path.empty()) return top;
    if (chain.empty()) extendBaseChain(chain, file, top["base"]);
    extendBaseChain(chain, base_path, top["base"]);
    const ConfigNode base = loadLayered(base_path, check, chain);
    check(base);
    YAML::Node own = YAML::Clone(top.yaml());
    own.remove("base");
    return ConfigNode(overlay(base.yaml(), own), file + " (over " + base_path + ")", "", 1);
}

}  // namespace lidarmesh
