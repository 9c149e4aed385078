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
#include "stride/actuation/servo_command.hpp"
#include "stride/common/params.hpp"
#include "stride/node/message_checks.hpp"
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
          drive_(robot_.joint_names.size()) {
        for (const auto& j : robot_.joint_names) saturation_counter_.push_back("saturated/" + j);
        n.subscribe<joint_cmd_t>(
            "JOINT_CMD", [this](const joint_cmd_t& m) { onJointCmd(m); }, node::checkJointCmd);
        n.subscribe<servo_state_t>(
            "SERVO_STATE", [this](const servo_state_t& m) { onServoState(m); },
            node::checkServoState);
        n.subscribe<estop_t>("ESTOP", [this](const estop_t& m) { guard_.setEStop(m.stop); });
    }

    void tick(int64_t now_us) override {
        if (!servo_state_) return;  // nothing is known of the robot yet: command nothing
        publishJointState(now_us);
        const auto& cmd = guard_.current(now_us);
        node_.setState(guard_.stateText());
        actuation::servoCommand(cmd, measured_, actuator_, guard_.limits(), drive_);
        servo_cmd_t out{};
        out.utime = now_us;
        out.source_utime = guard_.mode() == actuation::GuardMode::Commanded ? source_utime_ : 0;
        out.num_joints = static_cast<int32_t>(robot_.joint_names.size());
        out.name = robot_.joint_names;
        out.position_rad = drive_.position_rad;
        out.p_gain = drive_.p_gain;
        out.torque_nm = drive_.torque_nm;
        out.damping_nm_s_rad = drive_.damping_nm_s_rad;
        out.mode.assign(out.num_joints, wireMode(drive_.mode));
        out.torque_enabled = true;
        for (std::size_t i = 0; i < drive_.torque_saturated.size(); ++i)
            if (drive_.torque_saturated[i]) node_.counters().increment(saturation_counter_[i]);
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
        measured_ = {js.position_rad, js.velocity_rad_s, js.battery_voltage_v};
        joint_state_ = std::move(js);
        servo_state_ = true;
        guard_.setHoldPose(joint_state_.position_rad);
    }

    static int8_t wireMode(actuation::CommandMode m) {
        if (m == actuation::CommandMode::kTorque) return servo_cmd_t::MODE_TORQUE;
        if (m == actuation::CommandMode::kDamping) return servo_cmd_t::MODE_DAMPING;
        return servo_cmd_t::MODE_POSITION;
    }

    // The joint state with what was commanded on the previous tick.
    void publishJointState(int64_t now_us) {
        joint_state_.utime = now_us;
        joint_state_.mode = wireMode(drive_.mode);
        joint_state_.command_torque_nm = drive_.torque_nm;
        joint_state_.torque_saturated.assign(drive_.torque_saturated.begin(),
                                             drive_.torque_saturated.end());
        node_.publish("JOINT_STATE", joint_state_);
    }

    node::Node& node_;
    node::RobotInfo robot_;
    actuation::CommandGuard guard_;
    std::vector<actuation::ActuatorParams> actuator_;  // per joint, robot order
    joint_state_t joint_state_{};
    bool servo_state_ = false;
    int64_t source_utime_ = 0;
    actuation::MeasuredJoints measured_;           // of the newest SERVO_STATE
    actuation::ServoCommand drive_;                // this tick's (JOINT_STATE: the previous tick's)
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
