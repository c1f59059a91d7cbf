// The Ceres pose graph (modules/loop_closure/ceres_pose_graph.hpp): a loop whose odometry
// drifted is pulled back by one loop edge; a wrong loop edge under the robust loss moves the
// graph little, where plain least squares would bend it.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/config_node.hpp"
#include "loop_closure/ceres_pose_graph.hpp"

using namespace lidarmesh;

namespace {

// A 100 m x 60 m rectangle driven in 1 m steps, back to its start.
std::vector<SE3> rectangle() {
    std::vector<SE3> poses;
    SE3 T;
    const int sides[4] = {100, 60, 100, 60};
    for (int side = 0; side < 4; ++side) {
        for (int i = 0; i < sides[side]; ++i) {
            poses.push_back(T);
            const double turn = (i == sides[side] - 1) ? M_PI / 2 : 0.0;
            T = T * SE3(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                        Eigen::Vector3d(1.0, 0.0, 0.0));
        }
    }
    poses.push_back(T);  // back at the start
    return poses;
}

// Odometry edges of `truth` with a yaw, pitch and translation bias per step: the drift, about
// 1.5 m at the end of the 320 m (0.5 %, ten times the simulated city's odometry).
PoseGraph drifted(const std::vector<SE3>& truth) {
    PoseGraph g;
    g.nodes.push_back(truth[0]);
    const SE3 bias(Eigen::AngleAxisd(5e-5, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                       Eigen::AngleAxisd(2e-5, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                   Eigen::Vector3d(0.002, 0.001, 0.0));
    for (std::size_t i = 1; i < truth.size(); ++i) {
        const SE3 odometry = truth[i - 1].inverse() * truth[i] * bias;
        g.nodes.push_back(g.nodes.back() * odometry);
        g.edges.push_back({i - 1, i, odometry, false});
    }
    return g;
}

double worstError(const PoseGraph& g, const std::vector<SE3>& truth) {
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        worst = std::max(worst, (g.nodes[i].translation() - truth[i].translation()).norm());
    }
    return worst;
}

CeresPoseGraph optimizer(const std::string& yaml) {
    return CeresPoseGraph(CeresPoseGraph::Config::fromYaml(ConfigNode::parse(yaml)));
}

}  // namespace

TEST_CASE("pose graph: one loop edge pulls a drifted loop back", "[loop_closure][pose_graph]") {
    const std::vector<SE3> truth = rectangle();
    PoseGraph g = drifted(truth);
    const double before = worstError(g, truth);
    const std::size_t last = truth.size() - 1;
    // The loop: the last pose seen from the first, as the verifier would measure it.
    g.edges.push_back({0, last, truth[0].inverse() * truth[last], true});
    const OptimizerReport report = optimizer("{}").optimize(g);
    const double after = worstError(g, truth);
    INFO("worst position error before " << before << " m, after " << after << " m");
    CHECK(before > 0.5);
    CHECK(report.final_cost < report.initial_cost);
    CHECK((g.nodes[last].translation() - truth[last].translation()).norm() < 0.05);
    CHECK(after < 0.5 * before);  // one loop edge: the middle of the drive keeps some
    CHECK(g.nodes[0].translation().norm() == 0.0);  // node 0 is held
}

TEST_CASE("pose graph: a wrong loop edge under the Cauchy loss moves the graph little",
          "[loop_closure][pose_graph]") {
    const std::vector<SE3> truth = rectangle();
    const PoseGraph start = drifted(truth);
    // A false loop: node 250 "is" node 40 shifted 15 m sideways (an aliased block).
    const SE3 wrong = truth[40].inverse() * truth[250] *
                      SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 15.0, 0.0));
    auto moved = [&](const std::string& yaml) {
        PoseGraph g = start;
        g.edges.push_back({40, 250, wrong, true});
        optimizer(yaml).optimize(g);
        double worst = 0.0;
        for (std::size_t i = 0; i < g.nodes.size(); ++i) {
            worst =
                std::max(worst, (g.nodes[i].translation() - start.nodes[i].translation()).norm());
        }
        return worst;
    };
    const double robust = moved("{loop_loss: cauchy}");
    const double plain = moved("{loop_loss: none}");
    INFO("largest move: Cauchy " << robust << " m, least squares " << plain << " m");
    CHECK(robust < 0.1 * plain);
    CHECK(plain > 5.0);
}
