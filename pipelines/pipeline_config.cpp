#include "pipelines/pipeline_config.hpp"

#include <set>
#include <string>

#include "core/config_layers.hpp"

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
}  // namespace

PipelineConfig PipelineConfig::fromYaml(const ConfigNode& root) {
    checkKeys(root,
              {"preprocess", "normals", "registration", "bootstrap", "tracking", "map", "poses"});
    PipelineConfig c;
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
    return c;
}

PipelineConfig PipelineConfig::load(const std::string& file) {
    return fromYaml(loadLayered(file, [](const ConfigNode& base) { fromYaml(base); }));
}

}  // namespace lidarmesh
