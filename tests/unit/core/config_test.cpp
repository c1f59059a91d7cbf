#include <catch2/catch.hpp>

#include "core/config.hpp"
#include "core/error.hpp"

using namespace lidarmesh;

namespace {
struct Inner : Config<Inner> {
    int count = 3;
    template <class V>
    void fields(V& v) {
        v("count", count);
    }
};
struct Sample : Config<Sample> {
    double scale = 0.5;
    int iterations = 30;
    bool enabled = true;
    std::string backend = "open3d";
    std::vector<double> list = {1.0, 2.5};
    Inner inner;
    template <class V>
    void fields(V& v) {
        v("scale", scale);
        v("iterations", iterations);
        v("enabled", enabled);
        v("backend", backend, Choices{"open3d", "pcl"});
        v("list", list);
        v("inner", inner);
    }
    void validate(const ConfigNode& node) const {
        require(scale > 0.0, node, "scale", "> 0", scale);
    }
};

Sample parse(const std::string& text) {
    return Sample::fromYaml(ConfigNode::parse(text, "test.yaml")["stage"]);
}
}  // namespace

TEST_CASE("Config reads fields and keeps defaults for missing keys", "[core][config]") {
    const Sample s = parse("stage:\n  scale: 0.25\n  backend: pcl\n  inner: {count: 9}\n");
    CHECK(s.scale == 0.25);
    CHECK(s.iterations == 30);
    CHECK(s.backend == "pcl");
    CHECK(s.inner.count == 9);
    CHECK(s.list == std::vector<double>{1.0, 2.5});
}

TEST_CASE("Config round trip is exact", "[core][config]") {
    Sample s;
    s.scale = 0.1 + 0.2;  // not representable in few digits
    s.iterations = -4;
    s.enabled = false;
    s.list = {1e-300, 3.0, -7.125};
    s.inner.count = 11;
    const Sample back = Sample::fromYaml(ConfigNode(s.toYaml(), "<rt>", "stage", 0));
    CHECK(back == s);
    back.toYaml();
    Sample other = s;
    other.inner.count = 12;
    CHECK(other != s);
}

TEST_CASE("Config rejects unknown keys, naming the key, line and valid keys", "[core][config]") {
    REQUIRE_THROWS_AS(parse("stage:\n  scale: 1.0\n  scal: 2.0\n"), ConfigError);
    REQUIRE_THROWS_WITH(parse("stage:\n  scale: 1.0\n  scal: 2.0\n"),
                        Catch::Contains("test.yaml:3") && Catch::Contains("stage.scal") &&
                            Catch::Contains("unknown key") && Catch::Contains("scale"));
}

TEST_CASE("Config rejects wrong types with the line", "[core][config]") {
    REQUIRE_THROWS_WITH(parse("stage:\n  scale: fast\n"), Catch::Contains("test.yaml:2") &&
                                                              Catch::Contains("stage.scale") &&
                                                              Catch::Contains("number"));
    REQUIRE_THROWS_WITH(parse("stage:\n  iterations: 2.5\n"), Catch::Contains("integer"));
    REQUIRE_THROWS_WITH(parse("stage:\n  enabled: maybe\n"), Catch::Contains("boolean"));
    REQUIRE_THROWS_WITH(parse("stage:\n  scale: [1, 2]\n"), Catch::Contains("got a list"));
    REQUIRE_THROWS_WITH(parse("stage:\n  list: 3\n"), Catch::Contains("expected a list"));
    REQUIRE_THROWS_WITH(parse("stage:\n  backend: vtk\n"),
                        Catch::Contains("'vtk' is not valid") && Catch::Contains("open3d, pcl"));
    REQUIRE_THROWS_WITH(parse("stage:\n  scale: .nan\n"), Catch::Contains("finite"));
}

TEST_CASE("Config validate() rejects out-of-range values", "[core][config]") {
    REQUIRE_THROWS_WITH(parse("stage:\n  scale: -1\n"),
                        Catch::Contains("stage.scale") && Catch::Contains("must be > 0"));
}

TEST_CASE("Invalid YAML is a ConfigError with file and line", "[core][config]") {
    REQUIRE_THROWS_WITH(ConfigNode::parse("a: [1, 2\nb: 3\n", "bad.yaml"),
                        Catch::Contains("bad.yaml:") && Catch::Contains("invalid YAML"));
    REQUIRE_THROWS_WITH(ConfigNode::load("/nonexistent/x.yaml"), Catch::Contains("cannot open"));
}
