#pragma once
// walking_control's controllers `zmp` and `classical` for the adult-size torque-controlled biped,
// the LCM adapter of stride::hzd::TorqueWalker:
// the steering paper's proposed law (ZMP, swing ankle rotation and partial joint angles
// controllers with the step-start polynomials u_c, ξ_xyc, eq. 10–31; stride::hzd::ZmpController)
// or its classical baseline (PD computed torque on all joints, eq. 38;
// stride::hzd::ComputedTorqueController), on the reference gait h^d(θ) of the robot's
// reference_gait.txt. Input: EST_STATE only (joint positions and velocities, support foot and
// contacts from state_estimator; never SIM_TRUTH). The stance leg and the step start come from
// stride::hzd::StanceTracker (the kinematic touchdown, the estimator's support switch as fallback).
// The stance foot is taken flat on level ground (gravity (0, 0, −g) in its frame), the paper's
// assumption that the ZMP law keeps true.
//
// Output: JOINT_CMD in MODE_TORQUE: Γ (eq. 1) as feed-forward torque, and as the reference of
// servo_driver's 1 kHz joint PD the state predicted prediction_s ahead under the commanded q̈
// (stiffness and damping from the settings; zero: pure torque control, the paper's). HZD_STATE
// per tick (hzd_state_t) and GAIT_STATE. No fresh EST_STATE: no JOINT_CMD (servo_driver's command
// timeout then puts the drives in their damping mode).
//
// Rate: walking_control.rate_hz 1000 for these controllers (config/overlays/adult_walk.yaml): the
// law is an exact linearisation applied through zero-order-held torques, and on the rigid model a
// 1 ms hold already leaves 1.7e-4 rad of q2 error per step (libs/hzd/README.md), so slower is
// worse; 1 kHz is the servo bus's and the estimator's rate, so faster buys nothing.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/hzd_state_t.hpp>
#include <stride/joint_cmd_t.hpp>

#include <functional>
#include <memory>
#include <string>

#include "stride/common/config.hpp"
#include "stride/hzd/torque_walker.hpp"
#include "stride/node/process.hpp"
#include "stride/node/robot_info.hpp"

namespace stride::walking_control {

using hzd::TorqueLaw;

/// walking_control.hzd (both laws).
struct HzdControlSettings {
    std::string reference_file = "reference_gait.txt";  ///< relative to the robot's directory
    double est_timeout_s = 0.005;                       ///< EST_STATE older than this: no JOINT_CMD
    double stiffness_nm_rad = 0.0;  ///< servo_driver joint PD about the predicted reference
    double damping_nm_s_rad = 0.0;
    hzd::TorqueWalkerParams walker;  ///< the tick's library object (same section, its keys)

    template <class V>
    void describe(V& v) {
        v.text("reference_file", reference_file, "reference gait h^d(theta), in the robot dir");
        v.param("est_timeout_s", est_timeout_s, {0.001, 1.0}, "s",
                "EST_STATE older than this: no JOINT_CMD (servo_driver damps)");
        v.param("stiffness_nm_rad", stiffness_nm_rad, {0.0, 1e4}, "N m/rad",
                "servo_driver joint PD stiffness about the predicted state (0: torque only)");
        v.param("damping_nm_s_rad", damping_nm_s_rad, {0.0, 1e3}, "N m s/rad",
                "servo_driver joint PD damping about the predicted state");
        walker.describe(v);
    }
};

/// walking_control.hzd, range-checked (common::readParams).
HzdControlSettings hzdControlSettings(const common::Config& section);

/// "zmp" or "classical" -> the law; anything else throws common::ConfigError.
TorqueLaw hzdLaw(const std::string& controller);

class HzdControl : public node::Process {
  public:
    /// Throws common::ConfigError when the robot is not a torque-controlled 14-joint biped or the
    /// reference does not match its joints.
    HzdControl(node::Node& n, const node::RobotInfo& robot, TorqueLaw law,
               const HzdControlSettings& settings);
    void tick(int64_t now_us) override;

  private:
    void onEst(const est_state_t& m);
    void publishState(int64_t now_us, int8_t status);

    node::Node& node_;
    node::RobotInfo robot_;
    HzdControlSettings settings_;
    std::unique_ptr<hzd::TorqueWalker> walker_;
    hzd::TorqueWalker::Input in_;
    est_state_t est_{};
    bool have_est_ = false;
    joint_cmd_t cmd_{};
    hzd_state_t hs_{};
    gait_state_t gs_{};
};

/// The controller as walking_control's process (walking_control.cpp chooses it by name).
std::function<std::unique_ptr<node::Process>(node::Node&)> hzdControlFactory(
    const node::RobotInfo& robot, TorqueLaw law, const HzdControlSettings& settings);

}  // namespace stride::walking_control
