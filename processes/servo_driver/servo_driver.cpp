// servo_driver: JOINT_CMD -> SERVO_CMD through the command guard and joint limits; SERVO_STATE ->
// JOINT_STATE. On the robot the servo bus replaces SERVO_CMD / SERVO_STATE; in simulation the
// simulator serves them.
//   Position robots (the kid): the actuator control scheme (fused-angle paper eq. 3) turns joint
//   setpoints into servo setpoints.
//   Torque robots (the adult; robot.yaml servo.control_mode: torque): each tick, on the newest
//   joint state, tau = feed-forward + joint PD of the command (actuation/torque_command.hpp),
//   clamped to the joint's torque limit; a clamp is counted (PROC_STATUS "saturated/<joint>") and
//   flagged in JOINT_STATE. No valid command, a timeout or an e-stop: the drives' damping mode.

#include <stride/estop_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>

#include <algorithm>
#include <optional>

#include "servo_driver.hpp"
#include "stride/actuation/actuator_control.hpp"
#include "stride/actuation/actuator_groups.hpp"
#include "stride/actuation/command_guard.hpp"
#include "stride/actuation/torque_command.hpp"
#include "stride/common/params.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"

namespace stride::processes {

namespace {

// servo_driver.actuator (every joint) and servo_driver.actuator_groups (a list of {name, joints,
// parameters that differ}) -> parameters per joint of the robot.
std::vector<actuation::ActuatorParams> actuatorParamsPerJoint(
    const common::Config& cfg, const actuation::ActuatorParams& defaults,
    const node::RobotInfo& robot) {
    std::vector<actuation::ActuatorGroup> groups;
    for (const auto& g : cfg.sectionList("actuator_groups")) {
        actuation::ActuatorGroup group;
        group.name = g.get<std::string>("name");
        group.joints = g.get<std::vector<std::string>>("joints");
        group.params = common::readParams(g, defaults);  // keys not given: as `defaults`
        groups.push_back(std::move(group));
    }
    try {
        return actuation::paramsPerJoint(robot.joint_names, defaults, groups);
    } catch (const std::invalid_argument& e) {
        cfg.fail("actuator_groups", e.what());
    }
}

class ServoDriver : public node::Process {
  public:
    ServoDriver(node::Node& n, node::RobotInfo robot, actuation::CommandGuardParams guard_params,
                std::vector<actuation::ActuatorParams> actuator)
        : node_(n),
          robot_(std::move(robot)),
          guard_(robot_.limits, guard_params),
          actuator_(std::move(actuator)),
          last_torque_nm_(robot_.joint_names.size(), 0.0),
          last_saturated_(robot_.joint_names.size(), false) {
        for (const auto& j : robot_.joint_names) saturation_counter_.push_back("saturated/" + j);
        n.subscribe<joint_cmd_t>(
            "JOINT_CMD", [this](const joint_cmd_t& m) { onJointCmd(m); },
            [](const joint_cmd_t& m) -> std::string {
                if (!node::allFinite(m.position_rad) || !node::allFinite(m.velocity_rad_s) ||
                    !node::allFinite(m.acceleration_rad_s2) ||
                    !node::allFinite(m.feedforward_torque_nm) || !node::allFinite(m.compliance) ||
                    !node::allFinite(m.stiffness_nm_rad) || !node::allFinite(m.damping_nm_s_rad))
                    return "nan";
                if (m.mode != joint_cmd_t::MODE_POSITION && m.mode != joint_cmd_t::MODE_TORQUE)
                    return "mode";
                return "";
            });
        n.subscribe<servo_state_t>(
            "SERVO_STATE", [this](const servo_state_t& m) { onServoState(m); },
            [](const servo_state_t& m) -> std::string {
                if (!node::allFinite(m.position_rad) || !node::allFinite(m.velocity_rad_s) ||
                    !std::isfinite(m.battery_voltage_v))
                    return "nan";
                return "";
            });
        n.subscribe<estop_t>("ESTOP", [this](const estop_t& m) { guard_.setEStop(m.stop); });
    }

    void tick(int64_t now_us) override {
        if (!servo_state_) return;  // nothing is known of the robot yet: command nothing
        publishJointState(now_us);
        const auto& cmd = guard_.current(now_us);
        node_.setState(guard_.stateText());
        servo_cmd_t out{};
        out.utime = now_us;
        out.source_utime = guard_.mode() == actuation::GuardMode::Commanded ? source_utime_ : 0;
        out.num_joints = static_cast<int32_t>(robot_.joint_names.size());
        out.name = robot_.joint_names;
        out.position_rad.resize(out.num_joints);
        out.p_gain.assign(out.num_joints, 0.0);
        out.torque_nm.assign(out.num_joints, 0.0);
        out.damping_nm_s_rad.assign(out.num_joints, 0.0);
        std::fill(last_saturated_.begin(), last_saturated_.end(), false);
        std::fill(last_torque_nm_.begin(), last_torque_nm_.end(), 0.0);
        switch (cmd.mode) {
            case actuation::CommandMode::kPosition:
                last_mode_ = servo_cmd_t::MODE_POSITION;
                for (int i = 0; i < out.num_joints; ++i) {
                    const auto sp =
                        actuation::servoSetpoint(cmd.joints[i], joint_state_.battery_voltage_v,
                                                 actuator_[i], cmd.use_feedforward);
                    out.position_rad[i] = sp.position_rad;
                    out.p_gain[i] = sp.p_gain;
                }
                break;
            case actuation::CommandMode::kTorque:
                last_mode_ = servo_cmd_t::MODE_TORQUE;
                for (int i = 0; i < out.num_joints; ++i) {
                    const auto t = actuation::jointTorque(
                        cmd.joints[i], joint_state_.position_rad[i], joint_state_.velocity_rad_s[i],
                        robot_.limits[i].max_torque_nm);
                    out.position_rad[i] = cmd.joints[i].position_rad;
                    out.torque_nm[i] = t.torque_nm;
                    last_torque_nm_[i] = t.torque_nm;
                    last_saturated_[i] = t.saturated;
                    if (t.saturated) node_.counters().increment(saturation_counter_[i]);
                }
                break;
            case actuation::CommandMode::kDamping:
                last_mode_ = servo_cmd_t::MODE_DAMPING;
                for (int i = 0; i < out.num_joints; ++i) {
                    out.position_rad[i] = joint_state_.position_rad[i];
                    out.damping_nm_s_rad[i] = cmd.joints[i].damping_nm_s_rad;
                }
                break;
        }
        out.mode.assign(out.num_joints, last_mode_);
        out.torque_enabled = true;
        node_.publish("SERVO_CMD", out);
    }

  private:
    void onJointCmd(const joint_cmd_t& m) {
        const auto idx = node::mapJoints(robot_, m.name);
        actuation::GuardedCommand cmd;
        cmd.joints.resize(robot_.joint_names.size());
        std::vector<bool> seen(robot_.joint_names.size(), false);
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (idx[k] < 0) return node_.reject("JOINT_CMD", "unknown_joint");
            cmd.joints[idx[k]] = {m.position_rad[k],          m.velocity_rad_s[k],
                                  m.feedforward_torque_nm[k], m.compliance[k],
                                  m.stiffness_nm_rad[k],      m.damping_nm_s_rad[k]};
            seen[idx[k]] = true;
        }
        for (bool s : seen) {
            if (!s) return node_.reject("JOINT_CMD", "missing_joint");
        }
        cmd.use_feedforward = m.use_feedforward;
        cmd.mode = m.mode == joint_cmd_t::MODE_TORQUE ? actuation::CommandMode::kTorque
                                                      : actuation::CommandMode::kPosition;
        const std::string why = guard_.accept(cmd, node_.nowUs());
        if (!why.empty()) return node_.reject("JOINT_CMD", why);
        source_utime_ = m.source_utime;
    }

    void onServoState(const servo_state_t& m) {
        const auto idx = node::mapJoints(robot_, m.name);
        joint_state_t js{};
        js.num_joints = static_cast<int32_t>(robot_.joint_names.size());
        js.name = robot_.joint_names;
        js.position_rad.assign(js.num_joints, 0.0);
        js.velocity_rad_s.assign(js.num_joints, 0.0);
        js.torque_nm.assign(js.num_joints, 0.0);
        int found = 0;
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (idx[k] < 0) continue;  // a servo we do not drive (e.g. neck): ignore
            js.position_rad[idx[k]] = m.position_rad[k];
            js.velocity_rad_s[idx[k]] = m.velocity_rad_s[k];
            js.torque_nm[idx[k]] = m.torque_nm[k];
            ++found;
        }
        if (found != js.num_joints) return node_.reject("SERVO_STATE", "missing_joint");
        js.battery_voltage_v = m.battery_voltage_v;
        joint_state_ = std::move(js);
        servo_state_ = true;
        guard_.setHoldPose(joint_state_.position_rad);
    }

    // The joint state with what was commanded on the previous tick.
    void publishJointState(int64_t now_us) {
        joint_state_.utime = now_us;
        joint_state_.mode = last_mode_;
        joint_state_.command_torque_nm = last_torque_nm_;
        joint_state_.torque_saturated.assign(last_saturated_.begin(), last_saturated_.end());
        node_.publish("JOINT_STATE", joint_state_);
    }

    node::Node& node_;
    node::RobotInfo robot_;
    actuation::CommandGuard guard_;
    std::vector<actuation::ActuatorParams> actuator_;  // per joint, robot order
    joint_state_t joint_state_{};
    bool servo_state_ = false;
    int64_t source_utime_ = 0;
    // The previous tick's command, for JOINT_STATE.
    int8_t last_mode_ = servo_cmd_t::MODE_POSITION;
    std::vector<double> last_torque_nm_;
    std::vector<bool> last_saturated_;
    std::vector<std::string> saturation_counter_;  // "saturated/<joint>"
};

}  // namespace

node::ProcessSpec servoDriverSpec(const node::ProcessArgs& args) {
    const std::string name = "servo_driver";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    const auto p = common::readParams<ServoDriverParams>(cfg);
    auto robot = node::loadRobotInfo(args.robot_dir);
    actuation::CommandGuardParams gp = p.guard;
    gp.control = robot.servo.control_mode;
    auto actuator = actuatorParamsPerJoint(cfg, p.actuator, robot);
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [robot, gp, actuator](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<ServoDriver>(n, robot, gp, actuator);
            }};
}

}  // namespace stride::processes
