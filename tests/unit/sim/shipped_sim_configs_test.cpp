// configs/sim/*.yaml: city.yaml shows the defaults, and city_hard.yaml turns on what real
// drives have and the default city lacks.

#include <catch2/catch.hpp>

#include "core/config_node.hpp"
#include "sim/simulation_config.hpp"
#include "sim/simulator.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {
SimulationConfig shipped(const std::string& name) {
    return readSimulationConfig(ConfigNode::load(test::shippedConfig("sim/" + name)));
}
}  // namespace

TEST_CASE("configs/sim/city.yaml shows the defaults", "[sim][config]") {
    CHECK(shipped("city.yaml") == SimulationConfig{});
}

TEST_CASE("configs/sim/city_hard.yaml turns every realism option on", "[sim][config]") {
    SimulationConfig c = shipped("city_hard.yaml");
    const SimulationConfig d;
    CHECK(c.world == "city");
    CHECK(c.lidar.motion_distortion);
    CHECK(c.city.moving_cars > 0);
    CHECK(c.lidar.foliage_depth > 0.0);
    CHECK(c.lidar.foliage_pass > 0.0);
    CHECK(c.city.clutter > 0.0);
    CHECK(c.city.corner_radius < d.city.corner_radius);
    CHECK(c.trajectory.max_speed > d.trajectory.max_speed);
    CHECK(c.trajectory.steering_transition > d.trajectory.steering_transition);

    // Its first frame: stamped points, and fewer of them than the default city's, for the
    // returns lost in the foliage.
    c.frames = 1;
    SimulationConfig plain;
    plain.frames = 1;
    const Measurement hard = Simulator(c).frame(0), easy = Simulator(plain).frame(0);
    CHECK(hard.scan.hasTimes());
    CHECK(hard.scan.size() < easy.scan.size());
}
