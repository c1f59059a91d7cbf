// Configuration files through `base:` layering (core/config_layers.hpp, what every pipeline
// and experiment YAML is read with): a.yaml over the bases it names, then every value decoded
// the way the stage Configs decode their fields (core/config.hpp). Needs only lidarmesh_core;
// pipeline_config and experiment_config go on to build the stages.
#include <vector>

#include "core/config.hpp"
#include "core/config_layers.hpp"
#include "core/error.hpp"
#include "support/fuzz_files.hpp"
#include "support/fuzz_target.hpp"

namespace lidarmesh::fuzz {

namespace {

template <class T>
void tryDecode(const ConfigNode& node) {
    T value{};
    try {
        config_detail::decode(node, value);
    } catch (const ConfigError&) {
    }
}

void walk(const ConfigNode& node, int depth) {
    if (depth > 64) return;
    const YAML::Node& yaml = node.yaml();
    if (yaml.IsScalar()) {
        tryDecode<bool>(node);
        tryDecode<int>(node);
        tryDecode<double>(node);
        tryDecode<std::string>(node);
    } else if (yaml.IsMap()) {
        for (auto it = yaml.begin(); it != yaml.end(); ++it) {
            walk(node[it->first.Scalar()], depth + 1);
        }
    }
}

}  // namespace

void fuzzOne(const std::string& bytes) {
    const ConfigNode root =
        loadLayered(writeFiles(bytes).front(), [&](const ConfigNode& base) { walk(base, 0); });
    walk(root, 0);
    // What a run writes next to its results: the resolved configuration as YAML text.
    YAML::Emitter out;
    out << root.yaml();
}

}  // namespace lidarmesh::fuzz
