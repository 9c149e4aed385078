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
#include "stride/common/params.hpp"
#include "stride/control/pd_gravity_hold.hpp"
#include "stride/node/options.hpp"
#include "stride/node/process.hpp"
#include "stride/node/robot_info.hpp"
#include "walking_control.hpp"

namespace stride::walking_control {

/// One entry of walking_control.pd_gravity.gains (`joints`, and both gains, are required).
using PdGravityGains = control::JointGainSet;

/// walking_control.pd_gravity. `gains` is a list of PdGravityGains; every joint of the robot must
/// be in exactly one entry (only checked when the controller runs: the kid robot's group never
/// selects it).
struct PdGravitySettings {
    using Ref = control::PdGravityHoldParams::GravityReference;
    std::vector<PdGravityGains> gains;
    Ref gravity_reference = Ref::kFeetFlat;
    double est_timeout_s = 0.05;
    template <class V>
    void describe(V& v) {
        v.choice("gravity_reference", gravity_reference,
                 {{"feet_flat", Ref::kFeetFlat},
                  {"attitude", Ref::kAttitude},
                  {"upright_trunk", Ref::kUprightTrunk}},
                 "which gravity the feed-forward compensates (PdGravityHoldParams)");
        v.param("est_timeout_s", est_timeout_s, {0.001, 10.0}, "s",
                "EST_STATE older than this: stop commanding");
    }
};

PdGravitySettings pdGravitySettings(const common::Config& section);

/// The controller's factory (a stride::node::Process on the node it is given). Throws
/// common::ConfigError when the gains do not cover the robot's joints or the robot is not
/// torque-controlled.
ProcessFactory pdGravityFactory(const node::RobotInfo& robot, const PdGravitySettings& settings);

}  // namespace stride::walking_control
