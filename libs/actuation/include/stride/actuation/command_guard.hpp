#pragma once
// The servo driver's safety layer: validates joint commands, enforces joint limits and falls
// back to a safe pose when commands stop arriving or an e-stop is active.

#include <cstdint>
#include <string>
#include <vector>

#include "stride/actuation/actuator_control.hpp"

namespace stride::actuation {

struct JointLimit {
    std::string name;
    double lower_rad = -3.14;
    double upper_rad = 3.14;
    double max_velocity_rad_s = 10.0;
};

struct CommandGuardParams {
    double command_timeout_s = 0.1;  // no valid JOINT_CMD for this long: hold the safe pose
    double safe_compliance = 0.6;    // compliance while holding the safe pose
    double max_step_rad = 0.35;      // a command jumping further than this from the last accepted
                                     // one is rejected (a controller glitch, not a motion)
};

enum class GuardMode { WaitingForCommand, Commanded, TimedOutHolding, EStopHolding };
const char* toString(GuardMode m);

struct GuardedCommand {
    std::vector<JointSetpoint> joints;
    bool use_feedforward = false;
};

class CommandGuard {
public:
    CommandGuard(std::vector<JointLimit> limits, CommandGuardParams params);

    // Checks a command (joint order as in the limits). Returns "" if accepted, else the reason
    // ("nan", "size", "range", "jump"); an accepted command is clamped into the joint limits.
    std::string accept(const GuardedCommand& cmd, int64_t now_us);

    // Called with the measured positions until the first command, so the safe pose before any
    // command is "where the robot is".
    void setHoldPose(const std::vector<double>& positions_rad);

    void setEStop(bool stop) { estop_ = stop; }

    // The command to send now: the last accepted command, or the safe hold pose.
    const GuardedCommand& current(int64_t now_us);
    GuardMode mode() const { return mode_; }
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
