#pragma once
// A registry of the implementations of one stage interface, keyed by the `type` string that
// selects them in YAML. An implementation `Impl` has a nested `Impl::Config` (a
// lidarmesh::Config) and a constructor `explicit Impl(const Impl::Config&)`; registering it
// is one line:  registry.add<HuberKernel>("huber", "Huber M-estimator");

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/config_node.hpp"
#include "core/error.hpp"

namespace lidarmesh {

template <class Interface>
class Registry {
public:
    struct Entry {
        std::string description;
        std::function<std::unique_ptr<Interface>(const ConfigNode&)> create;
        // The full configuration with every default filled in, `type` first.
        std::function<YAML::Node(const ConfigNode&)> resolve;
        // Checks fromYaml(toYaml(c)) == c for the configuration read from the node.
        std::function<bool(const ConfigNode&)> roundTrips;
        std::function<std::vector<FieldDescriber::Field>()> describe;
    };

    explicit Registry(std::string kind) : kind_(std::move(kind)) {}

    template <class Impl>
    void add(const std::string& name, std::string description) {
        using C = typename Impl::Config;
        Entry e;
        e.description = std::move(description);
        e.create = [](const ConfigNode& node) {
            return std::make_unique<Impl>(C::fromYaml(node, {"type"}));
        };
        e.resolve = [name](const ConfigNode& node) {
            YAML::Node out(YAML::NodeType::Map);
            out["type"] = name;
            const YAML::Node fields = C::fromYaml(node, {"type"}).toYaml();
            for (auto it = fields.begin(); it != fields.end(); ++it) out[it->first] = it->second;
            return out;
        };
        e.roundTrips = [](const ConfigNode& node) {
            const C c = C::fromYaml(node, {"type"});
            const C back = C::fromYaml(ConfigNode(c.toYaml(), "<round trip>", node.path(), 0));
            return back == c;
        };
        e.describe = [] { return C{}.describe(); };
        entries_[name] = std::move(e);
    }

    const std::string& kind() const { return kind_; }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& [name, e] : entries_) out.push_back(name);
        return out;
    }
    bool contains(const std::string& name) const { return entries_.count(name) > 0; }

    // The stage type named by node["type"] (or `default_type` when the node or its type key
    // is absent); an unknown name is a ConfigError listing the valid ones.
    std::string typeOf(const ConfigNode& node, const std::string& default_type = "") const {
        const ConfigNode type = node["type"];
        if (node.defined() && !node.isMap()) {
            node.fail("expected a map with a 'type' key; valid types: " + validNames());
        }
        std::string name = default_type;
        if (type.defined()) {
            if (!type.yaml().IsScalar()) type.fail("expected a " + kind_ + " type name");
            name = type.yaml().Scalar();
        }
        if (name.empty()) type.fail("missing " + kind_ + " type; valid types: " + validNames());
        if (!contains(name)) {
            type.fail("unknown " + kind_ + " type '" + name + "'; valid types: " + validNames());
        }
        return name;
    }
    const Entry& entry(const std::string& name) const { return entries_.at(name); }

    std::unique_ptr<Interface> create(const ConfigNode& node,
                                      const std::string& default_type = "") const {
        return entry(typeOf(node, default_type)).create(node);
    }
    YAML::Node resolve(const ConfigNode& node, const std::string& default_type = "") const {
        return entry(typeOf(node, default_type)).resolve(node);
    }

private:
    std::string validNames() const {
        std::string s;
        for (const auto& [name, e] : entries_) s += (s.empty() ? "" : ", ") + name;
        return s;
    }

    std::string kind_;
    std::map<std::string, Entry> entries_;
};

}  // namespace lidarmesh
