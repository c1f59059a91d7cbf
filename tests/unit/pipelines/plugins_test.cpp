// Stage plugins as a YAML names them: a missing one is refused before anything is built,
// naming the plugin, every place looked and the stages known without it; a library that is
// not a lidarmesh plugin is refused by name. (Loading a real plugin into the installed
// executable is the external_stage ctest.)

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "pipelines/odometry/pipeline_config.hpp"
#include "pipelines/stages/plugins.hpp"

using namespace lidarmesh;

namespace {
std::string configError(const std::string& yaml, const std::string& relative_to) {
    try {
        PipelineConfig::fromYaml(ConfigNode::parse(yaml, "lab.yaml"), relative_to);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("a YAML naming a missing plugin names it, where it was looked for, and the stages",
          "[pipeline][plugins]") {
    const std::string e =
        configError("map: {type: points}\nplugins: [libhampel_kernel.so]\n", "/srv/lab");
    CHECK_THAT(e, Catch::Contains("lab.yaml:2") && Catch::Contains("plugins[0]") &&
                      Catch::Contains("libhampel_kernel.so not found") &&
                      Catch::Contains("/srv/lab/libhampel_kernel.so") &&
                      Catch::Contains("LIDARMESH_PLUGIN_PATH") &&
                      Catch::Contains("kernel: cauchy, geman_mcclure, huber, none, tukey") &&
                      Catch::Contains("association: "));
    CHECK_THAT(configError("plugins: libhampel_kernel.so\n", ""),
               Catch::Contains("expected a list of plugin libraries"));
    CHECK(PipelineConfig::fromYaml(ConfigNode::parse("map: {type: points}\n")).plugins.empty());
}

TEST_CASE("a library without LIDARMESH_PLUGIN entry points is refused by name",
          "[pipeline][plugins]") {
    CHECK_THROWS_WITH(loadPlugin("/no/such/libplugin.so"),
                      Catch::Contains("/no/such/libplugin.so"));
    // Any shared library of the system will do: libm has no lidarmesh entry points.
    const std::string libm = "/lib/x86_64-linux-gnu/libm.so.6";
    CHECK_THROWS_WITH(loadPlugin(libm),
                      Catch::Contains(libm) && Catch::Contains("not a lidarmesh plugin"));
}
