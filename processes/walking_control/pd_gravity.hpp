#pragma once
// walking_control's controller `pd_gravity` for torque-controlled robots (the adult biped): holds
// the robot.yaml halt pose with stride::control::PdGravityHold on EST_STATE (joint positions and
// trunk attitude from state_estimator), both feet in support (0.5 / 0.5), and publishes JOINT_CMD
// in MODE_TORQUE (gravity torques as feed-forward, the joint PD as stiffness and damping, closed
// by servo_driver at 1 kHz) and GAIT_STATE. No EST_STATE, or one older than est_timeout_s: no
// JOINT_CMD, so servo_driver's command timeout puts the drives in their damping mode.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stride/common/config.hpp"
#include "stride/control/pd_gravity_hold.hpp"
#include "stride/node/options.hpp"
#include "stride/node/process.hpp"
#include "stride/node/robot_info.hpp"

namespace stride::walking_control {

struct PdGravityGains {
    std::vector<std::string> joints;
    double stiffness_nm_rad = 0.0;
    double damping_nm_s_rad = 0.0;
};

struct PdGravitySettings {
    std::vector<PdGravityGains> gains;
    control::PdGravityHoldParams::GravityReference gravity_reference =
        control::PdGravityHoldParams::GravityReference::kFeetFlat;
    double est_timeout_s = 0.05;  // EST_STATE older than this: stop commanding
};

/// walking_control.pd_gravity: `gains` is a list of {joints: [...], stiffness_nm_rad,
/// damping_nm_s_rad}; every joint of the robot must be in exactly one entry (only checked when the
/// controller runs: the kid robot's group never selects it). `gravity_reference` (feet_flat,
/// attitude, upright_trunk), `est_timeout_s`.
PdGravitySettings pdGravitySettings(const common::Config& section);

using ProcessFactory = std::function<std::unique_ptr<node::Process>(node::Node&)>;

/// The controller's factory (a stride::node::Process on the node it is given). Throws
/// common::ConfigError when the gains do not cover the robot's joints or the robot is not
/// torque-controlled.
ProcessFactory pdGravityFactory(const node::RobotInfo& robot, const PdGravitySettings& settings);

}  // namespace stride::walking_control
