// registration.gate (KISS-ICP's adaptive threshold): the gate is `initial` until a scan's
// prediction has been off by more than min_motion, then sigmas x the RMS of those deviations,
// each measured as the displacement it causes at max_range; the configuration is checked.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/config_node.hpp"
#include "core/error.hpp"
#include "registration/adaptive_gate.hpp"

using namespace lidarmesh;

namespace {

SE3 rotationAboutZ(double angle) {
    return SE3(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
               Eigen::Vector3d::Zero());
}

}  // namespace

TEST_CASE("adaptive gate: initial until the model is seen off, then sigmas x its RMS error",
          "[registration][gate]") {
    AdaptiveGateConfig c;
    c.adaptive = true;
    c.initial = 2.0;
    c.min_motion = 0.1;
    c.max_range = 50.0;
    c.sigmas = 3.0;
    AdaptiveGate gate(c);
    CHECK(gate.gate() == 2.0);
    // A rotation of theta moves a point at max_range by 2 r sin(theta / 2).
    CHECK(gate.modelError(rotationAboutZ(0.01)) == Approx(2.0 * 50.0 * std::sin(0.005)));
    CHECK(gate.modelError(SE3(Eigen::Matrix3d::Identity(), {0.0, 0.3, 0.4})) == Approx(0.5));
    // Deviations within min_motion say nothing.
    gate.update(SE3(Eigen::Matrix3d::Identity(), {0.05, 0.0, 0.0}));
    CHECK(gate.gate() == 2.0);
    gate.update(SE3(Eigen::Matrix3d::Identity(), {0.2, 0.0, 0.0}));
    CHECK(gate.gate() == Approx(3.0 * 0.2));
    const double e = 2.0 * 50.0 * std::sin(0.5 * 0.004);  // 0.2 m at 50 m
    gate.update(rotationAboutZ(0.004));
    CHECK(gate.gate() == Approx(3.0 * std::sqrt((0.04 + e * e) / 2.0)));
}

TEST_CASE("adaptive gate: its configuration is checked, naming the key", "[registration][gate]") {
    for (const auto& [yaml, key] :
         std::vector<std::pair<std::string, std::string>>{{"initial: 0\n", "initial"},
                                                          {"min_motion: -1\n", "min_motion"},
                                                          {"max_range: 0\n", "max_range"},
                                                          {"sigmas: 0\n", "sigmas"}}) {
        INFO(yaml);
        CHECK_THROWS_WITH(AdaptiveGateConfig::fromYaml(ConfigNode::parse(yaml, "gate.yaml")),
                          Catch::Contains(key));
    }
}
