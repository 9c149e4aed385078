#pragma once
// The servo bus command of a guarded joint command (command_guard.hpp), per joint in robot order:
//   kPosition: the actuator control scheme's setpoint and P gain (fused-angle paper eq. 3,
//              actuator_control.hpp) at the measured battery voltage;
//   kTorque:   tau = feed-forward + joint PD about the command on the newest measured state,
//              clamped to the joint's torque limit (torque_command.hpp), the clamp flagged;
//   kDamping:  the torque robots' safe state: hold where the joints are, with the command's
//              damping (the drives' damping mode).

#include <cstddef>
#include <vector>

#include "stride/actuation/actuator_control.hpp"
#include "stride/actuation/command_guard.hpp"

namespace stride::actuation {

/// The measured joint state the command is evaluated on (robot order).
struct MeasuredJoints {
    std::vector<double> position_rad;
    std::vector<double> velocity_rad_s;
    double battery_voltage_v = 0.0;
};

struct ServoCommand {
    CommandMode mode = CommandMode::kPosition;
    std::vector<double> position_rad;
    std::vector<double> p_gain;            ///< kPosition, else 0
    std::vector<double> torque_nm;         ///< kTorque (after the clamp), else 0
    std::vector<double> damping_nm_s_rad;  ///< kDamping, else 0
    std::vector<bool> torque_saturated;    ///< kTorque: the demanded torque was clamped
    /// All zero, position mode: what was commanded before the first command.
    explicit ServoCommand(std::size_t num_joints = 0);
};

/// `cmd`, `measured`, `actuators` and `limits` in the same joint order (the guard's), `out` sized
/// for it. Throws std::invalid_argument on a size mismatch.
void servoCommand(const GuardedCommand& cmd, const MeasuredJoints& measured,
                  const std::vector<ActuatorParams>& actuators,
                  const std::vector<JointLimit>& limits, ServoCommand& out);

}  // namespace stride::actuation
