#pragma once
// The sensor's motion: a car driving a RoadPath with a speed profile a driver would follow
// (cruise speeds that change from stretch to stretch, slowing for turns so that the lateral
// acceleration stays bounded, bounded acceleration and braking), the body's pitch and roll
// from grade, acceleration, cornering and road vibration, and the sensor `sensor_height` above
// the road (KITTI's Velodyne is 1.73 m up). Or a sensor standing still.
//
// With `steering_transition` L > 0 the car does not follow the lane's arcs exactly but the lane
// centre averaged over L metres (a box filter along the road): its heading is then the chord
// over +-L/2, and its curvature ramps linearly over L into and out of each turn, like a
// clothoid's (a steering wheel turns at a finite rate: at 360 deg/s, a steering ratio of 15
// and a 2.7 m wheelbase, the 5 m radius of configs/sim/city_hard.yaml takes 1.3 s, 5.5 m at
// the 4.2 m/s of its turns). The road's own arcs (L = 0) step the yaw rate from 0 to that of
// the turn within a metre.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/config.hpp"
#include "core/se3.hpp"
#include "sim/road_path.hpp"

namespace lidarmesh::sim {

struct TrajectoryConfig : lidarmesh::Config<TrajectoryConfig> {
    double max_speed = 12.0;              // m/s
    double start_speed = 8.0;             // m/s at frame 0
    double speed_variation = 0.3;         // cruise speed per stretch in [(1 - v) max, max]
    double acceleration = 1.5;            // m/s^2, most the car speeds up
    double deceleration = 2.5;            // m/s^2, most it brakes
    double lateral_acceleration = 2.0;    // m/s^2 in turns
    double sensor_height = 1.73;          // m above the road
    double start = 0.0;                   // m along the route from the world's start point
    double roll_per_acceleration = 0.5;   // deg per m/s^2 of lateral acceleration
    double pitch_per_acceleration = 0.4;  // deg per m/s^2 of longitudinal acceleration
    double vibration = 0.1;               // deg, amplitude of road-induced pitch and roll
    double steering_transition = 0.0;     // m over which the curvature ramps (0: the arcs)

    template <class V>
    void fields(V& v) {
        v("max_speed", max_speed, "[m/s]");
        v("start_speed", start_speed, "speed at frame 0 [m/s]");
        v("speed_variation", speed_variation,
          "cruise speeds vary in [(1 - x) max_speed, max_speed]");
        v("acceleration", acceleration, "[m/s^2]");
        v("deceleration", deceleration, "braking [m/s^2]");
        v("lateral_acceleration", lateral_acceleration, "most in turns [m/s^2]");
        v("sensor_height", sensor_height, "above the road [m]");
        v("start", start, "metres along the route from the world's start point");
        v("roll_per_acceleration", roll_per_acceleration, "body roll [deg per m/s^2]");
        v("pitch_per_acceleration", pitch_per_acceleration, "body pitch [deg per m/s^2]");
        v("vibration", vibration, "road vibration amplitude [deg]");
        v("steering_transition", steering_transition,
          "metres over which the path's curvature ramps into and out of a turn (0: the road's "
          "arcs)");
    }
    void validate(const ConfigNode& node) const;
};

class VehicleTrajectory {
public:
    // Drives `route` from arc length `start` for `duration` seconds. Throws ConfigError if an
    // open route ends before that.
    VehicleTrajectory(std::shared_ptr<const RoadPath> route, double start,
                      const TrajectoryConfig& config, double duration, std::uint64_t seed);
    // A sensor that stands still at `pose`.
    static VehicleTrajectory stationary(const SE3& pose);

    SE3 poseAt(double t) const;         // sensor to world
    double distanceAt(double t) const;  // along the route since t = 0
    double speedAt(double t) const;

private:
    VehicleTrajectory() = default;
    struct State {
        double s, v, a;  // distance, speed, acceleration (constant until the next state)
        double t;
        double a_long, a_lat;  // smoothed, for the body's pitch and roll
    };
    std::size_t stateAt(double t) const;
    // The path driven at arc length s of the route: the lane centre, or with a steering
    // transition its average over the transition; and the unit direction of travel there.
    Eigen::Vector3d pathPosition(double s) const;
    Eigen::Vector3d pathTangent(double s) const;
    double pathCurvature(double s) const;  // 1/m, > 0 turning left, over 4 m

    std::shared_ptr<const RoadPath> route_;  // null: stationary
    SE3 stationary_pose_;
    double start_ = 0.0;
    TrajectoryConfig config_;
    std::vector<State> states_;  // every 0.5 m of distance
    double vibration_phase_[2] = {0.0, 0.0};
};

}  // namespace lidarmesh::sim
