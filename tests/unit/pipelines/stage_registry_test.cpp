// Every registered stage of every kind: its defaults round-trip through YAML exactly, it can
// be built from its own resolved configuration, and unknown types, keys and wrong types are
// errors that name the file, the key and what would be valid.

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "pipelines/stages/builtin_stages.hpp"
#include "registration/kernel.hpp"

using namespace lidarmesh;

TEST_CASE("Every registered stage round-trips its config", "[registry]") {
    std::size_t stages = 0;
    forEachStageKind([&](const StageKindInfo& kind) {
        for (const auto& name : kind.names) {
            INFO(kind.kind << " '" << name << "'");
            const ConfigNode node = ConfigNode::parse("type: " + name + "\n", "defaults.yaml");
            CHECK(kind.roundTrips(name, node));
            CHECK_NOTHROW(kind.create(node));
            ++stages;
        }
    });
    // normals 3, association 4, metric 3, kernel 6, pruner 3, map 2 at least.
    CHECK(stages >= 21);
}

TEST_CASE("Round trip holds for non-default values too", "[registry]") {
    const ConfigNode node = ConfigNode::parse("type: huber\nscale: 0.123456789012345\n");
    CHECK(kernelRegistry().entry("huber").roundTrips(node));
    const YAML::Node resolved = kernelRegistry().resolve(node);
    CHECK(resolved["type"].as<std::string>() == "huber");
    CHECK(resolved["scale"].as<double>() == 0.123456789012345);
}

TEST_CASE("Unknown stage type lists the valid names", "[registry]") {
    const ConfigNode node = ConfigNode::parse("kernel:\n  type: hubr\n", "p.yaml")["kernel"];
    REQUIRE_THROWS_AS(kernelRegistry().create(node), ConfigError);
    REQUIRE_THROWS_WITH(kernelRegistry().create(node),
                        Catch::Contains("p.yaml:2") && Catch::Contains("kernel.type") &&
                            Catch::Contains("unknown kernel type 'hubr'") &&
                            Catch::Contains("cauchy, geman_mcclure, huber, none, tukey"));
}

TEST_CASE("Unknown key and wrong type of a stage are errors", "[registry]") {
    const ConfigNode root = ConfigNode::parse(
        "a:\n  type: huber\n  sigma: 1\nb:\n  type: huber\n  scale: big\n", "k.yaml");
    REQUIRE_THROWS_WITH(kernelRegistry().create(root["a"]),
                        Catch::Contains("k.yaml:3") && Catch::Contains("a.sigma") &&
                            Catch::Contains("valid keys here: scale, type"));
    REQUIRE_THROWS_WITH(kernelRegistry().create(root["b"]),
                        Catch::Contains("k.yaml:6") && Catch::Contains("b.scale") &&
                            Catch::Contains("expected a finite number, got 'big'"));
}
