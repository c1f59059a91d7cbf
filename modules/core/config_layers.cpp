#include "core/config_layers.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace lidarmesh {

YAML::Node overlay(const YAML::Node& base, const YAML::Node& over) {
    if (!over.IsMap() || !base.IsMap()) return YAML::Clone(over);
    const YAML::Node type_base = base["type"], type_over = over["type"];
    if (type_over && type_base && type_over.Scalar() != type_base.Scalar()) {
        return YAML::Clone(over);
    }
    YAML::Node out = YAML::Clone(base);
    for (auto it = over.begin(); it != over.end(); ++it) {
        const std::string key = it->first.Scalar();
        const YAML::Node mine = out[key];
        out[key] = mine ? overlay(mine, it->second) : YAML::Clone(it->second);
    }
    return out;
}

ConfigNode loadLayer(const std::string& file, std::string& base_path) {
    ConfigNode node = ConfigNode::load(file);
    base_path.clear();
    const ConfigNode base = node["base"];
    if (!base.defined()) return node;
    if (!base.yaml().IsScalar()) base.fail("expected the path of a base configuration file");
    const std::filesystem::path p(base.yaml().Scalar());
    base_path = (p.is_absolute() ? p : std::filesystem::path(file).parent_path() / p).string();
    // The error_code form: a name the file system refuses (too long, say) is an error here,
    // not an exception of the standard library.
    std::error_code ec;
    const bool exists = std::filesystem::exists(base_path, ec);
    if (ec) base.fail("base configuration '" + base_path + "' cannot be read: " + ec.message());
    if (!exists) base.fail("base configuration '" + base_path + "' does not exist");
    return node;
}

void extendBaseChain(std::vector<std::string>& chain, const std::string& file,
                     const ConfigNode& base) {
    // The same file by any relative path: compared as canonical paths.
    std::error_code ec;
    std::string id = std::filesystem::weakly_canonical(file, ec).string();
    if (ec) id = file;
    std::string names;
    for (const auto& f : chain) names += std::filesystem::path(f).filename().string() + " -> ";
    names += std::filesystem::path(id).filename().string();
    for (const auto& f : chain) {
        if (f == id) {
            base.fail("the bases form a cycle (" + names +
                      "); a file cannot be its own base, directly or through others");
        }
    }
    if (chain.size() > 16) base.fail("more than 16 nested bases (" + names + ")");
    chain.push_back(id);
}

}  // namespace lidarmesh
