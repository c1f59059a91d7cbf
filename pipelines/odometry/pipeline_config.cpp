#include "pipelines/odometry/pipeline_config.hpp"

#include <filesystem>
#include <set>
#include <string>

#include "core/config_layers.hpp"
#include "core/error.hpp"
#include "pipelines/stages/plugins.hpp"

namespace lidarmesh {

namespace {
// A section must be a map whose keys are all in `valid`.
void checkKeys(const ConfigNode& node, const std::set<std::string>& valid) {
    if (!node.defined()) return;
    if (!node.isMap()) node.fail("expected a map");
    std::string list;
    for (const auto& k : valid) list += (list.empty() ? "" : ", ") + k;
    for (auto it = node.yaml().begin(); it != node.yaml().end(); ++it) {
        const std::string key = it->first.Scalar();
        if (valid.count(key)) continue;
        node[key].fail("unknown key; valid keys here: " + list);
    }
}

// `plugins: [a.so, ...]`, each found now so that a missing one is named with its line.
std::vector<std::string> pluginPaths(const ConfigNode& node, const std::string& relative_to) {
    std::vector<std::string> paths;
    if (!node.defined()) return paths;
    if (!node.yaml().IsSequence()) node.fail("expected a list of plugin libraries");
    for (std::size_t i = 0; i < node.yaml().size(); ++i) {
        const YAML::Node yaml = node.yaml()[i];
        const int line = yaml.Mark().line >= 0 ? yaml.Mark().line + 1 : node.line();
        const ConfigNode item(yaml, node.file(), node.path() + "[" + std::to_string(i) + "]", line);
        if (!item.yaml().IsScalar()) item.fail("expected the path of a plugin library");
        try {
            paths.push_back(findPlugin(item.yaml().Scalar(), relative_to));
        } catch (const ConfigError& e) {
            item.fail(e.what());
        }
    }
    return paths;
}
}  // namespace

PipelineConfig PipelineConfig::fromYaml(const ConfigNode& root, const std::string& relative_to) {
    checkKeys(root, {"preprocess", "normals", "registration", "bootstrap", "tracking", "map",
                     "poses", "plugins", "loop_closure"});
    PipelineConfig c;
    c.plugins = pluginPaths(root["plugins"], relative_to);
    c.preprocess = PreprocessConfig::fromYaml(root["preprocess"]);
    c.normals = root["normals"];
    const ConfigNode reg = root["registration"];
    checkKeys(reg, {"association", "metric", "kernel", "solver", "gate"});
    c.association = reg["association"];
    c.metric = reg["metric"];
    c.kernel = reg["kernel"];
    c.solver = SolverConfig::fromYaml(reg["solver"]);
    c.gate = AdaptiveGateConfig::fromYaml(reg["gate"]);
    const ConfigNode boot = root["bootstrap"];
    checkKeys(boot, {"scans", "association", "map"});
    if (boot["scans"].defined()) {
        config_detail::decode(boot["scans"], c.bootstrap_scans);
        require(c.bootstrap_scans >= 0, boot, "scans", ">= 0", c.bootstrap_scans);
    }
    c.bootstrap_association = boot["association"];
    c.bootstrap_map = boot["map"];
    c.tracking = TrackingConfig::fromYaml(root["tracking"]);
    c.map = root["map"];
    c.poses = PosesConfig::fromYaml(root["poses"]);
    if (root["loop_closure"].defined()) {
        c.loop_closure = LoopClosureConfig::parse(root["loop_closure"]);
    }
    return c;
}

PipelineConfig PipelineConfig::load(const std::string& file) {
    const std::string dir = std::filesystem::path(file).parent_path().string();
    return fromYaml(loadLayered(file, [&](const ConfigNode& base) { fromYaml(base, dir); }), dir);
}

}  // namespace lidarmesh
