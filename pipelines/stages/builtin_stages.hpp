#pragma once
// Every stage kind and its registry, in one place, for listing and for tests that loop over
// all registered stages (e.g. the configuration round trip).

#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/config_node.hpp"

namespace lidarmesh {

struct StageKindInfo {
    std::string kind;  // "kernel"
    std::vector<std::string> names;
    std::vector<std::string> descriptions;
    std::vector<std::vector<FieldDescriber::Field>> fields;
    // For name i: fromYaml(toYaml(c)) == c, for the config read from `node`.
    std::function<bool(const std::string& name, const ConfigNode& node)> roundTrips;
    // For name i: builds the stage from `node` (throws ConfigError on bad settings).
    std::function<void(const ConfigNode& node)> create;
};

void forEachStageKind(const std::function<void(const StageKindInfo&)>& visit);

}  // namespace lidarmesh
