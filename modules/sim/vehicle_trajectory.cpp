#include "sim/vehicle_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "sim/random.hpp"
#include "sim/units.hpp"

namespace lidarmesh::sim {

void TrajectoryConfig::validate(const ConfigNode& node) const {
    require(max_speed > 0.0 && max_speed <= 40.0, node, "max_speed", "in (0, 40] m/s", max_speed);
    require(start_speed >= 0.0 && start_speed <= max_speed, node, "start_speed",
            "in [0, max_speed]", start_speed);
    require(speed_variation >= 0.0 && speed_variation < 1.0, node, "speed_variation", "in [0, 1)",
            speed_variation);
    require(acceleration > 0.0 && acceleration <= 10.0, node, "acceleration", "in (0, 10]",
            acceleration);
    require(deceleration > 0.0 && deceleration <= 10.0, node, "deceleration", "in (0, 10]",
            deceleration);
    require(lateral_acceleration > 0.0 && lateral_acceleration <= 10.0, node,
            "lateral_acceleration", "in (0, 10]", lateral_acceleration);
    require(sensor_height > 0.0 && sensor_height <= 10.0, node, "sensor_height", "in (0, 10] m",
            sensor_height);
    require(start >= 0.0, node, "start", ">= 0", start);
    require(roll_per_acceleration >= 0.0 && roll_per_acceleration <= 5.0, node,
            "roll_per_acceleration", "in [0, 5]", roll_per_acceleration);
    require(pitch_per_acceleration >= 0.0 && pitch_per_acceleration <= 5.0, node,
            "pitch_per_acceleration", "in [0, 5]", pitch_per_acceleration);
    require(vibration >= 0.0 && vibration <= 5.0, node, "vibration", "in [0, 5] deg", vibration);
    require(steering_transition >= 0.0 && steering_transition <= 50.0, node, "steering_transition",
            "in [0, 50] m", steering_transition);
}

namespace {

constexpr double kStep = 0.5;             // m between states
constexpr int kSmoothing = 8;             // states each side: the body reacts over ~8 m
constexpr double kEndMargin = 10.0;       // m kept clear of an open route's end
constexpr double kCurvatureWindow = 4.0;  // m over which the speed limits read the curvature
constexpr double kAverageStep = 0.05;     // m between the samples of a transition's average

std::vector<double> movingAverage(const std::vector<double>& x, int half) {
    std::vector<double> out(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::size_t lo = i >= static_cast<std::size_t>(half) ? i - half : 0;
        const std::size_t hi = std::min(x.size() - 1, i + half);
        double sum = 0.0;
        for (std::size_t j = lo; j <= hi; ++j) sum += x[j];
        out[i] = sum / static_cast<double>(hi - lo + 1);
    }
    return out;
}

}  // namespace

VehicleTrajectory VehicleTrajectory::stationary(const SE3& pose) {
    VehicleTrajectory t;
    t.stationary_pose_ = pose;
    return t;
}

VehicleTrajectory::VehicleTrajectory(std::shared_ptr<const RoadPath> route, double start,
                                     const TrajectoryConfig& config, double duration,
                                     std::uint64_t seed)
    : route_(std::move(route)), start_(start), config_(config) {
    Rng rng(seed);
    const double needed = config.max_speed * duration + 2.0 * kEndMargin;
    const double available = route_->closed() ? std::numeric_limits<double>::infinity()
                                              : route_->length() - start - kEndMargin;
    const double distance = std::min(needed, available);
    const auto n = static_cast<std::size_t>(std::ceil(std::max(distance, kStep) / kStep)) + 1;

    // Speed limits: the stretch's cruise speed, and sqrt(a_lat / curvature) in turns.
    std::vector<double> limit(n), curvature(n);
    double cruise = 0.0, stretch_end = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double s = k * kStep;
        if (s >= stretch_end) {
            cruise = config.max_speed * rng.uniform(1.0 - config.speed_variation, 1.0);
            stretch_end += rng.uniform(150.0, 400.0);
        }
        curvature[k] = pathCurvature(start + s);
        const double k_abs = std::abs(curvature[k]);
        limit[k] = k_abs > 1e-9 ? std::min(cruise, std::sqrt(config.lateral_acceleration / k_abs))
                                : cruise;
    }
    if (distance >= available) limit.back() = 0.0;  // stop before an open route ends

    // The fastest profile within the limits, the acceleration and the braking bounds: a
    // forward pass (speeding up) and a backward pass (braking in time).
    std::vector<double> v(n);
    v[0] = std::min(config.start_speed, limit[0]);
    for (std::size_t k = 1; k < n; ++k) {
        v[k] =
            std::min(limit[k], std::sqrt(v[k - 1] * v[k - 1] + 2.0 * config.acceleration * kStep));
    }
    for (std::size_t k = n - 1; k-- > 0;) {
        v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2.0 * config.deceleration * kStep));
    }

    states_.resize(n);
    std::vector<double> a_long(n, 0.0), a_lat(n);
    double t = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        State& st = states_[k];
        st.s = k * kStep;
        st.v = v[k];
        st.t = t;
        if (k + 1 < n) {
            st.a = (v[k + 1] * v[k + 1] - v[k] * v[k]) / (2.0 * kStep);
            t += 2.0 * kStep / std::max(v[k] + v[k + 1], 1e-9);
        } else {
            st.a = 0.0;
        }
        a_long[k] = st.a;
        a_lat[k] = v[k] * v[k] * curvature[k];
    }
    if (states_.back().t < duration) {
        throw ConfigError("the route is " + std::to_string(static_cast<int>(route_->length())) +
                          " m long: too short for " + std::to_string(duration) +
                          " s of driving from " + std::to_string(static_cast<int>(start)) +
                          " m; make the road longer or simulate fewer frames");
    }
    a_long = movingAverage(a_long, kSmoothing);
    a_lat = movingAverage(a_lat, kSmoothing);
    for (std::size_t k = 0; k < n; ++k) {
        states_[k].a_long = a_long[k];
        states_[k].a_lat = a_lat[k];
    }
    vibration_phase_[0] = rng.uniform(0.0, 2.0 * kPi);
    vibration_phase_[1] = rng.uniform(0.0, 2.0 * kPi);
}

Eigen::Vector3d VehicleTrajectory::pathPosition(double s) const {
    const double L = config_.steering_transition;
    if (L <= 0.0) return route_->position(s);
    // The box filter's mean by the midpoint rule; on a straight it is the lane centre itself.
    const int n = std::max(1, static_cast<int>(std::ceil(L / kAverageStep)));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) sum += route_->position(s - 0.5 * L + (i + 0.5) * L / n);
    return sum / static_cast<double>(n);
}

Eigen::Vector3d VehicleTrajectory::pathTangent(double s) const {
    const double L = config_.steering_transition;
    if (L <= 0.0) return route_->tangent(s);
    // d/ds of the mean of position over [s - L/2, s + L/2] is the chord across it, over L.
    return (route_->position(s + 0.5 * L) - route_->position(s - 0.5 * L)).normalized();
}

double VehicleTrajectory::pathCurvature(double s) const {
    if (config_.steering_transition <= 0.0) return route_->curvature(s, kCurvatureWindow);
    const double half = 0.5 * kCurvatureWindow;
    const Eigen::Vector3d a = pathTangent(s - half), b = pathTangent(s + half);
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.head<2>().dot(b.head<2>()));
    return turn / kCurvatureWindow;
}

std::size_t VehicleTrajectory::stateAt(double t) const {
    const auto it = std::upper_bound(states_.begin(), states_.end(), t,
                                     [](double x, const State& s) { return x < s.t; });
    const std::size_t i =
        it == states_.begin() ? 0 : static_cast<std::size_t>(it - states_.begin()) - 1;
    return std::min(i, states_.size() - 2);
}

double VehicleTrajectory::distanceAt(double t) const {
    if (!route_) return 0.0;
    const State& st = states_[stateAt(t)];
    const double tau = std::max(t - st.t, 0.0);
    const double s = st.s + st.v * tau + 0.5 * st.a * tau * tau;
    return std::clamp(s, st.s, st.s + kStep);
}

double VehicleTrajectory::speedAt(double t) const {
    if (!route_) return 0.0;
    const std::size_t k = stateAt(t);
    const State& st = states_[k];
    return std::clamp(st.v + st.a * std::max(t - st.t, 0.0), std::min(st.v, states_[k + 1].v),
                      std::max(st.v, states_[k + 1].v));
}

SE3 VehicleTrajectory::poseAt(double t) const {
    if (!route_) return stationary_pose_;
    const std::size_t k = stateAt(t);
    const State& st = states_[k];
    const State& next = states_[k + 1];
    const double s = distanceAt(t);
    const double f = (s - st.s) / kStep;
    const double a_long = (1.0 - f) * st.a_long + f * next.a_long;
    const double a_lat = (1.0 - f) * st.a_lat + f * next.a_lat;

    const Eigen::Vector3d tangent = pathTangent(start_ + s);
    const double yaw = std::atan2(tangent.y(), tangent.x());
    const double grade = std::atan2(tangent.z(), tangent.head<2>().norm());
    const double vib = config_.vibration;
    // Nose up when climbing and when accelerating (squat), rolled to the outside of a turn.
    const double pitch = grade + deg2rad(config_.pitch_per_acceleration * a_long +
                                         vib * std::sin(2.0 * kPi * 1.7 * t + vibration_phase_[0]));
    const double roll = deg2rad(config_.roll_per_acceleration * a_lat +
                                vib * std::sin(2.0 * kPi * 2.3 * t + vibration_phase_[1]));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d road = pathPosition(start_ + s);
    return SE3(R, road + R * Eigen::Vector3d(0.0, 0.0, config_.sensor_height));
}

}  // namespace lidarmesh::sim
