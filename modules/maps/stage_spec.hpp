#pragma once
// A stage nested in another stage's configuration, e.g. the mesher inside the mesh map:
//
//   map: {type: mesh, mesher: {type: poisson, depth: 10}, pruner: {type: density_quantile}}
//
// As a Config field it reads the sub-section through the sub-stage's registry (unknown types
// and keys fail there, with the line), writes the sub-stage's resolved configuration (every
// default filled in, `type` first), and compares by that resolved form. `Slot` names the
// registry and the type used when the sub-section is absent:
//
//   struct MesherSlot {
//       using Interface = Mesher;
//       static Registry<Mesher>& registry() { return mesherRegistry(); }
//       static constexpr const char* default_type = "poisson";
//   };

#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config_node.hpp"
#include "core/registry.hpp"

namespace lidarmesh {

template <class Slot>
class StageSpec {
public:
    using Interface = typename Slot::Interface;

    StageSpec() : resolved_(Slot::registry().resolve(ConfigNode(), Slot::default_type)) {}
    // `type` alone (or with settings): what a program writes instead of YAML.
    static StageSpec of(const std::string& yaml) {
        return fromYaml(ConfigNode::parse(yaml, "<" + Slot::registry().kind() + ">"));
    }

    // Marks this as a nested configuration for the field visitors; it has no fields of its own.
    template <class V>
    void fields(V&) {}
    static StageSpec fromYaml(const ConfigNode& node) {
        StageSpec s;
        s.resolved_ = Slot::registry().resolve(node, Slot::default_type);
        s.node_ = node;
        return s;
    }
    // In flow style: one line, `{type: poisson, depth: 10, ...}`.
    YAML::Node toYaml() const {
        YAML::Node out = YAML::Clone(resolved_);
        out.SetStyle(YAML::EmitterStyle::Flow);
        return out;
    }
    bool operator==(const StageSpec& other) const {
        return YAML::Dump(resolved_) == YAML::Dump(other.resolved_);
    }
    bool operator!=(const StageSpec& other) const { return !(*this == other); }

    std::string type() const { return resolved_["type"].template as<std::string>(); }
    // Where the sub-section was written (undefined for a default), for error messages.
    const ConfigNode& node() const { return node_; }
    std::unique_ptr<Interface> create() const {
        return Slot::registry().create(
            ConfigNode(YAML::Clone(resolved_), node_.file(), node_.path(), node_.line()));
    }

private:
    YAML::Node resolved_;
    ConfigNode node_;
};

}  // namespace lidarmesh
