#pragma once
// The entry points of a stage plugin (see pipelines/stages/plugins.hpp). In the plugin's one .cpp:
//
//   void registerMyStages() { kernelRegistry().add<MyKernel>("my_kernel", "what it is"); }
//   LIDARMESH_PLUGIN(registerMyStages)
//
// The registries are the host's: a plugin links no lidarmesh library (CMake target
// lidarmesh::plugin gives it the headers), so its calls resolve to the executable's symbols.
// The version it was built against is checked when it is loaded, because the stage interfaces
// are C++ classes whose layout may change between versions.

#include "core/version.hpp"

#define LIDARMESH_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define LIDARMESH_PLUGIN(register_stages)                                                        \
    LIDARMESH_PLUGIN_EXPORT const char* lidarmesh_plugin_version() { return LIDARMESH_VERSION; } \
    LIDARMESH_PLUGIN_EXPORT void lidarmesh_plugin_register() { register_stages(); }
