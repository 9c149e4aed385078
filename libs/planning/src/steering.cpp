#include "stride/planning/steering.hpp"

#include "stride/math/rotations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stride::planning {

const char* toString(SteeringMode m) {
    switch (m) {
        case SteeringMode::kNone:
            return "none";
        case SteeringMode::kDirection:
            return "direction";
        case SteeringMode::kDoor:
            return "door";
        case SteeringMode::kDestination:
            return "destination";
    }
    return "?";
}

double walkingDirection(double left_yaw_rad, double right_yaw_rad) {
    return math::wrapAngle(right_yaw_rad + 0.5 * math::wrapAngle(left_yaw_rad - right_yaw_rad));
}

double directionTarget(double direction_rad) {
    return direction_rad;
}

double doorTarget(double door_y_m, double door_gain, double y_m) {
    // Eq. (53). Held within ±π/2 (walking across the line, never away from the door's side): the
    // paper's k1 < 1 keeps C_k small for its offsets; a far start would otherwise ask for a
    // direction pointing backwards.
    return std::clamp(door_gain * (door_y_m - y_m), -0.5 * std::numbers::pi,
                      0.5 * std::numbers::pi);
}

double destinationTarget(const Eigen::Vector2d& destination_m, const Eigen::Vector2d& position_m) {
    const double dx = destination_m.x() - position_m.x();
    const double dy = destination_m.y() - position_m.y();
    if (dx == 0.0 && dy == 0.0) return 0.0;
    // Eq. (54) with its two quadrant cases; dx = 0 is the limit ±π/2 of arctan.
    if (dx == 0.0) return dy > 0.0 ? 0.5 * std::numbers::pi : -0.5 * std::numbers::pi;
    const double a = std::atan(dy / dx);
    return dx >= 0.0 ? a : std::numbers::pi + a;
}

double saturateDirectionError(double error_rad, double saturation_rad) {
    return std::clamp(error_rad, -saturation_rad, saturation_rad);  // eq. (51)
}

SteeringOutput steer(const SteeringParams& params, const SteeringTarget& target,
                     const SteeringInput& in) {
    SteeringOutput out;
    switch (target.mode) {
        case SteeringMode::kNone:
            return out;
        case SteeringMode::kDirection:
            out.target_rad = directionTarget(target.direction_rad);
            break;
        case SteeringMode::kDoor:
            out.target_rad = doorTarget(target.door_y_m, target.door_gain, in.position_m.y());
            break;
        case SteeringMode::kDestination:
            out.distance_m = (target.destination_m - in.position_m).norm();
            if (out.distance_m <= params.arrival_radius_m) {
                out.reached = true;
                return out;
            }
            out.target_rad = destinationTarget(target.destination_m, in.position_m);
            break;
    }
    out.active = true;
    // Eq. (50) with q0* = 0; wrapped, as directions 2π apart are the same direction (the paper's
    // C = 180° turn and the π branch of eq. 54 need it).
    out.error_rad = math::wrapAngle(in.walking_direction_rad - out.target_rad);
    out.saturated_rad = saturateDirectionError(out.error_rad, params.saturation_rad);
    out.turn_rad = -params.turn_gain * out.saturated_rad;
    return out;
}

void validate(const SteeringParams& p) {
    auto fail = [](const std::string& f, const std::string& why) {
        throw std::invalid_argument("steering." + f + ": " + why);
    };
    if (!(p.saturation_rad > 0.0 && p.saturation_rad <= std::numbers::pi))
        fail("saturation_rad", "in (0, π]");
    if (!(p.turn_gain > 0.0 && p.turn_gain <= 1.0)) fail("turn_gain", "in (0, 1]");
    if (!(p.arrival_radius_m >= 0.0 && p.arrival_radius_m < 100.0))
        fail("arrival_radius_m", "in [0, 100)");
}

void validate(const SteeringTarget& t) {
    auto fail = [](const std::string& f, const std::string& why) {
        throw std::invalid_argument("steering target " + f + ": " + why);
    };
    if (!std::isfinite(t.direction_rad)) fail("direction_rad", "not finite");
    if (!std::isfinite(t.door_y_m) || std::abs(t.door_y_m) > 1e3) fail("door_y_m", "|y| <= 1000");
    // Eq. (53): 0 < k1 < 1 (rad/m).
    if (t.mode == SteeringMode::kDoor && !(t.door_gain > 0.0 && t.door_gain < 1.0))
        fail("door_gain", "k1 in (0, 1)");
    if (!t.destination_m.allFinite() || t.destination_m.cwiseAbs().maxCoeff() > 1e3)
        fail("destination_m", "finite, |x|, |y| <= 1000");
}

}  // namespace stride::planning
