#include "pipelines/stages/plugins.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/version.hpp"
#include "pipelines/stages/builtin_stages.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

std::mutex& pluginMutex() {
    static std::mutex m;
    return m;
}
std::vector<std::string>& addedDirectories() {
    static std::vector<std::string> dirs;
    return dirs;
}
// Canonical paths of the plugins loaded so far. They are never unloaded: their stages' code
// and the registry entries that point into it live as long as the process.
std::set<std::string>& loadedPlugins() {
    static std::set<std::string> loaded;
    return loaded;
}

std::string dlError() {
    const char* e = dlerror();
    return e ? e : "unknown dlopen error";
}

}  // namespace

std::string knownStages() {
    std::string out;
    forEachStageKind([&](const StageKindInfo& k) {
        out += (out.empty() ? "" : "; ") + k.kind + ":";
        for (std::size_t i = 0; i < k.names.size(); ++i) out += (i ? ", " : " ") + k.names[i];
    });
    return out;
}

void loadPlugin(const std::string& path) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(path, ec);
    if (ec) throw ConfigError("plugin " + path + ": " + ec.message());
    std::lock_guard<std::mutex> lock(pluginMutex());
    if (loadedPlugins().count(canonical.string())) return;
    // RTLD_NOW: a symbol the host does not export is an error here, not a crash later.
    void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw ConfigError("plugin " + path + ": cannot load it: " + dlError());
    using VersionFn = const char* (*)();
    using RegisterFn = void (*)();
    const auto version = reinterpret_cast<VersionFn>(dlsym(handle, "lidarmesh_plugin_version"));
    const auto registration =
        reinterpret_cast<RegisterFn>(dlsym(handle, "lidarmesh_plugin_register"));
    if (!version || !registration) {
        dlclose(handle);
        throw ConfigError("plugin " + path +
                          ": not a lidarmesh plugin (no LIDARMESH_PLUGIN(...) entry points)");
    }
    if (std::string(version()) != LIDARMESH_VERSION) {
        const std::string built = version();
        dlclose(handle);
        throw ConfigError("plugin " + path + " was built against lidarmesh " + built +
                          ", this is lidarmesh " + LIDARMESH_VERSION + "; rebuild it");
    }
    registration();
    loadedPlugins().insert(canonical.string());
}

std::vector<std::string> pluginDirectories() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("LIDARMESH_PLUGIN_PATH")) {
        std::stringstream list(env);
        std::string dir;
        while (std::getline(list, dir, ':')) {
            if (!dir.empty()) dirs.push_back(dir);
        }
    }
    std::lock_guard<std::mutex> lock(pluginMutex());
    for (const auto& d : addedDirectories()) dirs.push_back(d);
    return dirs;
}

void addPluginDirectory(const std::string& dir) {
    std::lock_guard<std::mutex> lock(pluginMutex());
    addedDirectories().push_back(dir);
}

void loadPluginDirectories() {
    for (const auto& dir : pluginDirectories()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) continue;
        std::set<std::string> libraries;  // sorted, so stages register in a fixed order
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && name.rfind("lib", 0) == 0 &&
                entry.path().extension() == ".so") {
                libraries.insert(entry.path().string());
            }
        }
        for (const auto& lib : libraries) loadPlugin(lib);
    }
}

std::string findPlugin(const std::string& name, const std::string& relative_to) {
    const fs::path given(name);
    std::vector<fs::path> candidates;
    if (given.is_absolute()) {
        candidates.push_back(given);
    } else {
        candidates.push_back(fs::path(relative_to.empty() ? "." : relative_to) / given);
        for (const auto& dir : pluginDirectories()) candidates.push_back(fs::path(dir) / given);
    }
    std::string looked;
    for (const auto& c : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
        looked += (looked.empty() ? "" : ", ") + c.string();
    }
    throw ConfigError("plugin " + name + " not found (looked for " + looked +
                      "; set LIDARMESH_PLUGIN_PATH to add a plugin directory); the stages known "
                      "without it are: " +
                      knownStages());
}

}  // namespace lidarmesh
