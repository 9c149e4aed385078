#pragma once
// The servo driver's safety layer: validates joint commands, enforces joint limits and falls
// back to a safe state when commands stop arriving or an e-stop is active: position servos hold
// a pose; torque-controlled drives go to their damping mode (the robot sinks slowly, it does not
// fall limp; DAMPING of SERVO_CMD, robot.yaml servo.groups.*.safe_damping_nm_s_rad).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "stride/actuation/actuator_control.hpp"

namespace stride::actuation {

struct JointLimit {
    std::string name;
    double lower_rad = -3.14;
    double upper_rad = 3.14;
    double max_velocity_rad_s = 10.0;
    double max_torque_nm = std::numeric_limits<double>::infinity();  // torque robots: clamp
    double safe_damping_nm_s_rad = 0.0;  // torque robots: the damping mode of the safe state
};

// How the robot's actuators are driven (robot.yaml servo.control_mode).
enum class ControlMode { kPosition, kTorque };
// What a (guarded) command asks of the actuators. kDamping is the torque robots' safe state; a
// controller cannot command it.
enum class CommandMode { kPosition, kTorque, kDamping };

// Torque commands (ControlMode::kTorque) with a larger joint PD are rejected ("range").
struct TorqueCommandLimits {
    double max_stiffness_nm_rad = 1.0e4;
    double max_damping_nm_s_rad = 1.0e3;
    template <class V>
    void describe(V& v) {
        v.param("max_stiffness_nm_rad", max_stiffness_nm_rad, {0.0, 1e6}, "N m/rad",
                "torque commands with a larger joint stiffness are rejected (range)");
        v.param("max_damping_nm_s_rad", max_damping_nm_s_rad, {0.0, 1e5}, "N m s/rad",
                "torque commands with a larger joint damping are rejected (range)");
    }
};

struct CommandGuardParams {
    double command_timeout_s = 0.1;  // no valid JOINT_CMD for this long: hold the safe pose
    double safe_compliance = 0.6;    // compliance while holding the safe pose
    double max_step_rad = 0.35;      // a command jumping further than this from the last accepted
                                     // one is rejected (a controller glitch, not a motion); torque
                                     // commands: only where the stiffness is not 0
    ControlMode control = ControlMode::kPosition;  // the robot's (set by the driver, not a key)
    TorqueCommandLimits torque;
    template <class V>
    void describe(V& v) {
        v.param("command_timeout_s", command_timeout_s, {0.005, 10.0}, "s",
                "no valid JOINT_CMD for this long: hold the safe pose (torque robots: damp)");
        v.param("safe_compliance", safe_compliance, {0.0, 1.0}, "",
                "compliance while holding the safe pose");
        v.param("max_step_rad", max_step_rad, {0.0, 6.3}, "rad",
                "a command jumping further from the last accepted one is rejected (jump)");
        v.section("torque", torque);
    }
};

enum class GuardMode { WaitingForCommand, Commanded, TimedOutHolding, EStopHolding };
const char* toString(GuardMode m);

struct GuardedCommand {
    std::vector<JointSetpoint> joints;
    bool use_feedforward = false;
    CommandMode mode = CommandMode::kPosition;
};

class CommandGuard {
  public:
    CommandGuard(std::vector<JointLimit> limits, CommandGuardParams params);

    // Checks a command (joint order as in the limits). Returns "" if accepted, else the reason
    // ("nan", "size", "range", "jump", "mode": not the robot's control mode); an accepted command
    // is clamped into the joint limits.
    std::string accept(const GuardedCommand& cmd, int64_t now_us);

    // Called with the measured positions until the first command, so the safe pose before any
    // command is "where the robot is".
    void setHoldPose(const std::vector<double>& positions_rad);

    void setEStop(bool stop) { estop_ = stop; }

    // The command to send now: the last accepted command, or the safe state (position robots:
    // the hold pose; torque robots: the damping mode).
    const GuardedCommand& current(int64_t now_us);
    GuardMode mode() const { return mode_; }
    // PROC_STATUS state text of mode() for this robot's control mode.
    const char* stateText() const;
    const std::vector<JointLimit>& limits() const { return limits_; }

  private:
    void holdLastPose();

    std::vector<JointLimit> limits_;
    CommandGuardParams params_;
    GuardedCommand last_;
    GuardedCommand hold_;
    bool have_command_ = false;
    bool have_hold_ = false;
    bool estop_ = false;
    int64_t last_accept_us_ = 0;
    GuardMode mode_ = GuardMode::WaitingForCommand;
};

}  // namespace stride::actuation
