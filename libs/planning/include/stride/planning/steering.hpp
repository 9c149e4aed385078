// Event-based steering of the steering paper §7.3–7.4: once per step (at the Poincaré section,
// here the touchdown that starts a step) the target walking direction C_k is computed from the
// robot's planar position and walking direction q0 (eq. 39), and the direction error δq0 of
// eq. (50) is saturated at Q_sat (eq. 51). The paper feeds the saturated error to its DLQR law
// (eq. 52); for a gait whose turning command is a yaw change per step (the kid robot's CPG through
// the step planner) the saturated error, scaled by a gain, is that yaw change directly: the
// walking direction then converges at up to Q_sat per step.
//
// Frames: world (x_s, y_s) of the paper, angles counter-clockwise from x_s. The paper's q0* (the
// direction of the reference gait) is 0 here: the planner's reference walks along its heading.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace stride::planning {

enum class SteeringMode : std::uint8_t {
    kNone,       ///< no target: no steering turn
    kDirection,  ///< walk along a fixed direction, C_k = q0^d (eq. 49)
    kDoor,  ///< converge to the line y = y^d, then walk along x_s: C_k = k1 (y^d − y_k) (eq. 53)
    kDestination,  ///< walk to (x^d, y^d): C_k = q_g,k (eq. 54–55)
};
const char* toString(SteeringMode m);

struct SteeringTarget {
    SteeringMode mode = SteeringMode::kNone;
    double direction_rad = 0.0;  ///< q0^d, kDirection
    double door_y_m = 0.0;       ///< y^d, kDoor
    double door_gain = 0.8;      ///< k1 in (0, 1), rad per m of lateral error, kDoor (paper: 0.8)
    Eigen::Vector2d destination_m = Eigen::Vector2d::Zero();  ///< (x^d, y^d), kDestination
};

struct SteeringParams {
    /// Q_sat of eq. (51), rad: the largest direction error acted on per step (paper: 9°).
    double saturation_rad = 9.0 * 3.14159265358979323846 / 180.0;
    /// Fraction of the saturated error turned per step, in (0, 1]: 1 turns the whole error (up to
    /// Q_sat) in one step; the paper's DLQR gain plays this role for its robot.
    double turn_gain = 1.0;
    /// kDestination: within this distance of the destination it counts as reached and the
    /// steering stops turning (eq. 54 is singular at the destination and flips by π past it), m.
    double arrival_radius_m = 0.15;

    template <class V>
    void describe(V& v) {
        v.param("saturation_rad", saturation_rad,
                {0.1 * 3.14159265358979323846 / 180.0, 90.0 * 3.14159265358979323846 / 180.0},
                "rad", "Q_sat of eq. (51): the largest turn per step (paper 9 deg)");
        v.param("turn_gain", turn_gain, {0.01, 1.0}, "",
                "fraction of the saturated direction error turned per step");
        v.param("arrival_radius_m", arrival_radius_m, {0.0, 10.0}, "m",
                "destination: reached within this, then no more turning");
    }
};

/// The robot at the Poincaré section of step k.
struct SteeringInput {
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< midpoint of the two feet, world
    double walking_direction_rad = 0.0;                    ///< q0 of eq. (39), world
};

struct SteeringOutput {
    bool active = false;      ///< a target is set (and, kDestination, not yet reached)
    bool reached = false;     ///< kDestination: within arrival_radius_m
    double target_rad = 0.0;  ///< q0* + C_k (q0* = 0), eq. (49), (53) or (55)
    double error_rad = 0.0;   ///< δq0,k = q0,k − (q0* + C_k), eq. (50), wrapped to (−π, π]
    double saturated_rad = 0.0;  ///< δq0,k-new, eq. (51)
    double turn_rad = 0.0;       ///< yaw change for this step: −turn_gain δq0,k-new
    double distance_m = 0.0;     ///< kDestination: distance to the destination
};

/// q0 = (q_l + q_r)/2, eq. (39), as the mean direction of the two foot yaws (well defined across
/// ±π: the half-way angle from q_r to q_l along their shorter arc).
double walkingDirection(double left_yaw_rad, double right_yaw_rad);
/// C_k of eq. (49): the desired direction itself.
double directionTarget(double direction_rad);
/// C_k of eq. (53): k1 (y^d − y_k).
double doorTarget(double door_y_m, double door_gain, double y_m);
/// q_g,k of eq. (54): the direction from the robot to the destination, arctan for x^d − x_k ≥ 0,
/// π + arctan otherwise (eq. 55: C_k = q_g,k). At the destination itself (0/0) it is 0.
double destinationTarget(const Eigen::Vector2d& destination_m, const Eigen::Vector2d& position_m);
/// δq0,k-new of eq. (51): the error clamped to ±Q_sat.
double saturateDirectionError(double error_rad, double saturation_rad);

/// Eq. (49)–(55) for one step.
SteeringOutput steer(const SteeringParams& params, const SteeringTarget& target,
                     const SteeringInput& in);

/// Throws std::invalid_argument naming the field if a parameter or target is out of range.
void validate(const SteeringParams& p);
void validate(const SteeringTarget& t);

}  // namespace stride::planning
