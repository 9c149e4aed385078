#pragma once
// One validator per message type, shared by every process that subscribes to it (node::Validator:
// "" accepts, otherwise the reject reason counted in PROC_STATUS, "nan" or "range"). Each checks
// what the message itself promises (finite numbers, enumerations in range, bounds every consumer
// relies on); what only one consumer needs (e.g. the step planner's DCM within reach) stays with
// that consumer. Header-only: the checks are a few comparisons each.

#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "stride/common/side.hpp"
#include "stride/node/node.hpp"

namespace stride::node {

// WALK_CMD: finite; |vx|, |vy| <= 2 m/s and |wz| <= 5 rad/s, beyond any biped's walking and the
// range the scenario player accepts (walk.wz_rad_s in [-5, 5]).
inline std::string checkWalkCmd(const walk_cmd_t& m) {
    if (!std::isfinite(m.vx_m_s) || !std::isfinite(m.vy_m_s) || !std::isfinite(m.wz_rad_s))
        return "nan";
    if (std::abs(m.vx_m_s) > 2.0 || std::abs(m.vy_m_s) > 2.0 || std::abs(m.wz_rad_s) > 5.0)
        return "range";
    return "";
}

// NAV_GOAL: the target's numbers finite, a known mode (the step planner's steering law checks
// the target's ranges).
inline std::string checkNavGoal(const nav_goal_t& m) {
    if (!std::isfinite(m.heading_rad) || !std::isfinite(m.target_x_m) ||
        !std::isfinite(m.target_y_m) || !std::isfinite(m.door_y_m) || !std::isfinite(m.door_gain))
        return "nan";
    if (m.mode < nav_goal_t::MODE_NONE || m.mode > nav_goal_t::MODE_DESTINATION) return "range";
    return "";
}

// EST_STATE: the attitude, fused angles, CoM, DCM and omega0 finite; support_foot 0 or 1;
// omega0 = sqrt(g / z0) in [0, 100] rad/s (z0 >= 1 mm).
inline std::string checkEstState(const est_state_t& m) {
    if (!allFinite(m.quat_wxyz, 4) || !allFinite(m.com_pos_m, 3) || !allFinite(m.com_vel_m_s, 3) ||
        !allFinite(m.dcm_m, 3) || !std::isfinite(m.omega0_rad_s) ||
        !std::isfinite(m.fused_yaw_rad) || !std::isfinite(m.fused_pitch_rad) ||
        !std::isfinite(m.fused_roll_rad))
        return "nan";
    if (!common::fromWire(m.support_foot).ok || m.omega0_rad_s < 0.0 || m.omega0_rad_s > 100.0)
        return "range";
    return "";
}

// EST_STATE for a joint-space controller (pd_gravity, the steering paper's laws): the shared
// check, the joints' positions and velocities finite, as many velocities as positions, and
// num_joints the robot's `joints` (0: the estimator has no joint state yet; the caller skips the
// message, it is not an error).
inline std::string checkEstStateJoints(const est_state_t& m, std::size_t joints) {
    const std::string why = checkEstState(m);
    if (!why.empty()) return why;
    if (!allFinite(m.joint_pos_rad) || !allFinite(m.joint_vel_rad_s)) return "nan";
    if (m.joint_pos_rad.size() != m.joint_vel_rad_s.size()) return "size";
    if (m.num_joints != 0 && static_cast<std::size_t>(m.num_joints) != joints) return "size";
    return "";
}

// GAIT_STATE: the phase (in [-pi, pi]) and the step frequency finite; support_foot 0 or 1.
inline std::string checkGaitState(const gait_state_t& m) {
    if (!std::isfinite(m.phase_rad) || !std::isfinite(m.gait_frequency_hz)) return "nan";
    if (std::abs(m.phase_rad) > std::numbers::pi + 1e-6 || !common::fromWire(m.support_foot).ok)
        return "range";
    return "";
}

// STEP_PLAN: the timing, landing and offset finite; the per-step yaw within a half turn;
// support_foot SIDE_LEFT or SIDE_RIGHT.
inline std::string checkStepPlan(const step_plan_t& m) {
    if (!std::isfinite(m.step_duration_s) || !std::isfinite(m.time_to_touchdown_s) ||
        !allFinite(m.landing_pos_m, 2) || !allFinite(m.dcm_offset_m, 2) ||
        !std::isfinite(m.landing_yaw_rad) || !std::isfinite(m.nominal_step_duration_s))
        return "nan";
    if (std::abs(m.landing_yaw_rad) > 3.2 || !common::fromWire(m.support_foot).ok) return "range";
    return "";
}

// IMU: finite; |gyro| <= 50 rad/s per axis, beyond any MEMS gyro's full scale.
inline std::string checkImu(const imu_t& m) {
    if (!allFinite(m.gyro_rad_s, 3) || !allFinite(m.accel_m_s2, 3) ||
        !std::isfinite(m.temperature_c))
        return "nan";
    for (double g : m.gyro_rad_s) {
        if (std::abs(g) > 50.0) return "range";
    }
    return "";
}

// JOINT_STATE: as many names as num_joints says (the arrays are sized by it), positions and
// velocities finite.
inline std::string checkJointState(const joint_state_t& m) {
    if (m.num_joints < 0 || static_cast<std::size_t>(m.num_joints) != m.name.size()) return "size";
    return allFinite(m.position_rad) && allFinite(m.velocity_rad_s) ? "" : "nan";
}

// JOINT_CMD: every setpoint finite, a mode a controller may command (position or torque; the
// damping mode is the servo driver's safe state, not a command).
inline std::string checkJointCmd(const joint_cmd_t& m) {
    if (!allFinite(m.position_rad) || !allFinite(m.velocity_rad_s) ||
        !allFinite(m.acceleration_rad_s2) || !allFinite(m.feedforward_torque_nm) ||
        !allFinite(m.compliance) || !allFinite(m.stiffness_nm_rad) ||
        !allFinite(m.damping_nm_s_rad))
        return "nan";
    if (m.mode != joint_cmd_t::MODE_POSITION && m.mode != joint_cmd_t::MODE_TORQUE) return "mode";
    return "";
}

// SERVO_STATE: positions, velocities and the battery voltage finite.
inline std::string checkServoState(const servo_state_t& m) {
    return allFinite(m.position_rad) && allFinite(m.velocity_rad_s) &&
                   std::isfinite(m.battery_voltage_v)
               ? ""
               : "nan";
}

// CALIB_CMD: a known kind, duration in (0, 600] s, the reference angle finite.
inline std::string checkCalibCmd(const calib_cmd_t& m) {
    if (m.kind < calib_cmd_t::GYRO_SCALE_LOW || m.kind > calib_cmd_t::GYRO_BIAS) return "kind";
    if (!std::isfinite(m.duration_s) || m.duration_s <= 0 || m.duration_s > 600) return "range";
    if (!std::isfinite(m.reference_angle_rad)) return "nan";
    return "";
}

// SERVO_CMD: finite; p gains in the servos' range [0, 254]; a known mode; damping >= 0. (The
// joint names are the robot's: the simulator checks them against its world.)
inline std::string checkServoCmd(const servo_cmd_t& m) {
    if (!allFinite(m.position_rad) || !allFinite(m.p_gain) || !allFinite(m.torque_nm) ||
        !allFinite(m.damping_nm_s_rad))
        return "nan";
    for (double g : m.p_gain) {
        if (g < 0.0 || g > 254.0) return "range";
    }
    for (int8_t mode : m.mode) {
        if (mode < servo_cmd_t::MODE_POSITION || mode > servo_cmd_t::MODE_DAMPING) return "mode";
    }
    for (double d : m.damping_nm_s_rad) {
        if (d < 0.0) return "range";
    }
    return "";
}

// SIM_CONTROL: every number finite; duration in [0, 60] s; a GROUND command names a known model.
inline std::string checkSimControl(const sim_control_t& m) {
    if (!allFinite(m.force_n, 3) || !allFinite(m.point_m, 3) || !std::isfinite(m.duration_s) ||
        !std::isfinite(m.step_height_m) || !std::isfinite(m.step_x_m) ||
        !std::isfinite(m.slope_rad) || !allFinite(m.gyro_bias_rad_s, 3) ||
        !allFinite(m.gyro_scale, 3) || !std::isfinite(m.temperature_c) ||
        !allFinite(m.hold_pos_m, 3) || !allFinite(m.hold_rpy_rad, 3))
        return "nan";
    if (m.duration_s < 0.0 || m.duration_s > 60.0) return "range";
    if (m.command == sim_control_t::GROUND && m.ground_model != sim_control_t::GROUND_RIGID &&
        m.ground_model != sim_control_t::GROUND_SOFT)
        return "range";
    return "";
}

}  // namespace stride::node
