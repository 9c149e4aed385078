#include "stride/actuation/servo_command.hpp"

#include <algorithm>
#include <stdexcept>

#include "stride/actuation/torque_command.hpp"

namespace stride::actuation {

ServoCommand::ServoCommand(std::size_t num_joints)
    : position_rad(num_joints, 0.0),
      p_gain(num_joints, 0.0),
      torque_nm(num_joints, 0.0),
      damping_nm_s_rad(num_joints, 0.0),
      torque_saturated(num_joints, false) {}

void servoCommand(const GuardedCommand& cmd, const MeasuredJoints& measured,
                  const std::vector<ActuatorParams>& actuators,
                  const std::vector<JointLimit>& limits, ServoCommand& out) {
    const std::size_t n = cmd.joints.size();
    if (measured.position_rad.size() != n || measured.velocity_rad_s.size() != n ||
        actuators.size() != n || limits.size() != n || out.position_rad.size() != n ||
        out.p_gain.size() != n || out.torque_nm.size() != n || out.damping_nm_s_rad.size() != n ||
        out.torque_saturated.size() != n)
        throw std::invalid_argument("servoCommand: joint counts differ");
    out.mode = cmd.mode;
    std::fill(out.p_gain.begin(), out.p_gain.end(), 0.0);
    std::fill(out.torque_nm.begin(), out.torque_nm.end(), 0.0);
    std::fill(out.damping_nm_s_rad.begin(), out.damping_nm_s_rad.end(), 0.0);
    std::fill(out.torque_saturated.begin(), out.torque_saturated.end(), false);
    for (std::size_t i = 0; i < n; ++i) {
        const JointSetpoint& sp = cmd.joints[i];
        switch (cmd.mode) {
            case CommandMode::kPosition: {
                // eq. (3): the setpoint offset that makes the P servo produce the torque.
                const auto s = servoSetpoint(sp, measured.battery_voltage_v, actuators[i],
                                             cmd.use_feedforward);
                out.position_rad[i] = s.position_rad;
                out.p_gain[i] = s.p_gain;
                break;
            }
            case CommandMode::kTorque: {
                const auto t = jointTorque(sp, measured.position_rad[i], measured.velocity_rad_s[i],
                                           limits[i].max_torque_nm);
                out.position_rad[i] = sp.position_rad;
                out.torque_nm[i] = t.torque_nm;
                out.torque_saturated[i] = t.saturated;
                break;
            }
            case CommandMode::kDamping:
                // Where the joints are: the drives resist motion only.
                out.position_rad[i] = measured.position_rad[i];
                out.damping_nm_s_rad[i] = sp.damping_nm_s_rad;
                break;
        }
    }
}

}  // namespace stride::actuation
