#pragma once
// loop_closure.optimizer: {type: ceres_pose_graph} - the pose graph solved with Ceres (2.1):
// each node a unit quaternion on ceres::EigenQuaternionManifold and a translation, each edge
// the residual of Ceres' pose_graph_3d example, [p_ab - p_measured, 2 vec(q_measured q_ab^-1)],
// weighted by the inverse standard deviations below. Loop edges are under a Cauchy loss of
// `loop_loss_scale` (in standard deviations), so a wrong loop that slipped through verification
// pulls with a bounded force and cannot bend the map; odometry edges are plain least squares.

#include "core/config.hpp"
#include "loop_closure/optimizer.hpp"

namespace lidarmesh {

class CeresPoseGraph : public PoseGraphOptimizer {
public:
    struct Config : lidarmesh::Config<Config> {
        double odometry_sigma_translation = 0.02;  // m per odometry edge
        double odometry_sigma_rotation = 0.002;    // rad per odometry edge
        double loop_sigma_translation = 0.05;      // m
        double loop_sigma_rotation = 0.005;        // rad
        std::string loop_loss = "cauchy";
        // In standard deviations. The trade-off (tests/unit/loop_closure/pose_graph_test.cpp):
        // a wider loss pulls a single large true correction home, but lets a wrong loop pull
        // harder (15 m off: 0.45 m of movement at 1, 3.5 m at 3, 14.6 m with no loss).
        double loop_loss_scale = 1.0;
        int max_iterations = 100;
        template <class V>
        void fields(V& v) {
            v("odometry_sigma_translation", odometry_sigma_translation,
              "standard deviation of an odometry edge's translation [m]");
            v("odometry_sigma_rotation", odometry_sigma_rotation,
              "standard deviation of an odometry edge's rotation [rad]");
            v("loop_sigma_translation", loop_sigma_translation,
              "standard deviation of a loop edge's translation [m]");
            v("loop_sigma_rotation", loop_sigma_rotation,
              "standard deviation of a loop edge's rotation [rad]");
            v("loop_loss", loop_loss, Choices{"cauchy", "huber", "none"},
              "robust loss on the loop edges");
            v("loop_loss_scale", loop_loss_scale, "the loss's scale [standard deviations]");
            v("max_iterations", max_iterations, "Levenberg-Marquardt iterations");
        }
        void validate(const ConfigNode& node) const {
            require(odometry_sigma_translation > 0.0, node, "odometry_sigma_translation", "> 0",
                    odometry_sigma_translation);
            require(odometry_sigma_rotation > 0.0, node, "odometry_sigma_rotation", "> 0",
                    odometry_sigma_rotation);
            require(loop_sigma_translation > 0.0, node, "loop_sigma_translation", "> 0",
                    loop_sigma_translation);
            require(loop_sigma_rotation > 0.0, node, "loop_sigma_rotation", "> 0",
                    loop_sigma_rotation);
            require(loop_loss_scale > 0.0, node, "loop_loss_scale", "> 0", loop_loss_scale);
            require(max_iterations >= 1, node, "max_iterations", ">= 1", max_iterations);
        }
    };
    explicit CeresPoseGraph(const Config& config) : config_(config) {}
    OptimizerReport optimize(PoseGraph& graph) const override;

private:
    Config config_;
};

}  // namespace lidarmesh
