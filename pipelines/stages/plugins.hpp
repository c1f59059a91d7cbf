#pragma once
// Stage plugins: shared libraries that add stages to the registries of the process that loads
// them - the lidarmesh executable (which exports its symbols for them) or the Python module.
// A plugin defines its entry points with LIDARMESH_PLUGIN (core/plugin.hpp).
//
// Where a plugin is found: a path in a YAML's `plugins:` list is taken relative to the YAML's
// folder, then to each plugin directory: those of LIDARMESH_PLUGIN_PATH (colon-separated),
// then the ones the host adds (the CLI adds <prefix>/lib/lidarmesh/plugins beside itself).

#include <string>
#include <vector>

namespace lidarmesh {

// Loads the library and calls its registration once (a second load of the same file is a
// no-op). ConfigError naming the file and what is wrong: unloadable, not a lidarmesh plugin,
// or built against another lidarmesh version.
void loadPlugin(const std::string& path);

// LIDARMESH_PLUGIN_PATH's directories, then the added ones, in search order.
std::vector<std::string> pluginDirectories();
void addPluginDirectory(const std::string& dir);

// Loads every lib*.so of every plugin directory (missing directories are skipped), so that
// their stages are listed and usable without a `plugins:` line.
void loadPluginDirectories();

// The plugin file `name` means, looked for in `relative_to` and then in the plugin
// directories; ConfigError naming every place looked and the stages known without it.
std::string findPlugin(const std::string& name, const std::string& relative_to);

// "kernel: none, huber, ...; metric: ..." - every registered stage, for error messages.
std::string knownStages();

}  // namespace lidarmesh
