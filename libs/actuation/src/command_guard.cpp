#include "stride/actuation/command_guard.hpp"

#include <algorithm>
#include <cmath>

namespace stride::actuation {

const char* toString(GuardMode m) {
    switch (m) {
        case GuardMode::WaitingForCommand:
            return "waiting for JOINT_CMD: holding measured pose";
        case GuardMode::Commanded:
            return "ok";
        case GuardMode::TimedOutHolding:
            return "JOINT_CMD timeout: holding last safe pose";
        case GuardMode::EStopHolding:
            return "e-stop: holding pose";
    }
    return "?";
}

const char* CommandGuard::stateText() const {
    if (params_.control == ControlMode::kPosition) return toString(mode_);
    switch (mode_) {
        case GuardMode::WaitingForCommand:
            return "waiting for JOINT_CMD: damping mode";
        case GuardMode::Commanded:
            return "ok";
        case GuardMode::TimedOutHolding:
            return "JOINT_CMD timeout: damping mode";
        case GuardMode::EStopHolding:
            return "e-stop: damping mode";
    }
    return "?";
}

CommandGuard::CommandGuard(std::vector<JointLimit> limits, CommandGuardParams params)
    : limits_(std::move(limits)), params_(params) {
    if (params_.control == ControlMode::kTorque) {
        // The torque robots' safe state is always the drives' damping mode.
        hold_.mode = CommandMode::kDamping;
        hold_.joints.resize(limits_.size());
        for (std::size_t i = 0; i < limits_.size(); ++i)
            hold_.joints[i].damping_nm_s_rad = limits_[i].safe_damping_nm_s_rad;
    }
}

std::string CommandGuard::accept(const GuardedCommand& cmd, int64_t now_us) {
    if (cmd.joints.size() != limits_.size()) return "size";
    const bool torque = params_.control == ControlMode::kTorque;
    if (cmd.mode != (torque ? CommandMode::kTorque : CommandMode::kPosition)) return "mode";
    for (const auto& j : cmd.joints) {
        if (!std::isfinite(j.position_rad) || !std::isfinite(j.velocity_rad_s) ||
            !std::isfinite(j.feedforward_torque_nm) || !std::isfinite(j.compliance) ||
            !std::isfinite(j.stiffness_nm_rad) || !std::isfinite(j.damping_nm_s_rad)) {
            return "nan";
        }
        if (j.compliance < 0.0 || j.compliance > 1.0) return "range";
        if (torque &&
            (j.stiffness_nm_rad < 0.0 || j.stiffness_nm_rad > params_.torque.max_stiffness_nm_rad ||
             j.damping_nm_s_rad < 0.0 || j.damping_nm_s_rad > params_.torque.max_damping_nm_s_rad))
            return "range";
    }
    const GuardedCommand& ref = have_command_ ? last_ : hold_;
    const bool check_jump = have_command_ || have_hold_;
    GuardedCommand clamped = cmd;
    for (std::size_t i = 0; i < limits_.size(); ++i) {
        auto& j = clamped.joints[i];
        const auto& lim = limits_[i];
        // A position far outside the joint range is not a slightly eager command: reject it.
        const double margin = 0.5;
        if (j.position_rad < lim.lower_rad - margin || j.position_rad > lim.upper_rad + margin) {
            return "range";
        }
        j.position_rad = std::clamp(j.position_rad, lim.lower_rad, lim.upper_rad);
        j.velocity_rad_s =
            std::clamp(j.velocity_rad_s, -lim.max_velocity_rad_s, lim.max_velocity_rad_s);
        // A torque command's position only matters through its stiffness.
        const bool pd = !torque || j.stiffness_nm_rad > 0.0;
        if (check_jump && pd &&
            std::abs(j.position_rad - ref.joints[i].position_rad) > params_.max_step_rad &&
            mode_ == GuardMode::Commanded) {
            return "jump";
        }
    }
    last_ = std::move(clamped);
    have_command_ = true;
    last_accept_us_ = now_us;
    return "";
}

void CommandGuard::setHoldPose(const std::vector<double>& positions_rad) {
    if (have_command_ || positions_rad.size() != limits_.size()) return;
    if (params_.control == ControlMode::kTorque) {
        // Damping needs no pose; the jump check of the first command needs none either.
        return;
    }
    hold_.joints.resize(limits_.size());
    for (std::size_t i = 0; i < limits_.size(); ++i) {
        hold_.joints[i] =
            JointSetpoint{std::clamp(positions_rad[i], limits_[i].lower_rad, limits_[i].upper_rad),
                          0.0, 0.0, params_.safe_compliance};
    }
    hold_.use_feedforward = false;
    have_hold_ = true;
}

void CommandGuard::holdLastPose() {
    if (params_.control == ControlMode::kTorque) return;  // hold_ is the damping mode
    hold_ = last_;
    for (auto& j : hold_.joints) {
        j.velocity_rad_s = 0.0;
        j.feedforward_torque_nm = 0.0;
        j.compliance = std::max(j.compliance, params_.safe_compliance);
    }
    hold_.use_feedforward = false;
}

const GuardedCommand& CommandGuard::current(int64_t now_us) {
    const bool fresh =
        have_command_ && (now_us - last_accept_us_) <= params_.command_timeout_s * 1e6;
    GuardMode next;
    if (estop_) {
        next = GuardMode::EStopHolding;
    } else if (!have_command_) {
        next = GuardMode::WaitingForCommand;
    } else if (fresh) {
        next = GuardMode::Commanded;
    } else {
        next = GuardMode::TimedOutHolding;
    }
    if ((next == GuardMode::TimedOutHolding || next == GuardMode::EStopHolding) &&
        mode_ == GuardMode::Commanded) {
        holdLastPose();  // freeze where the last good command was, without its feed-forward
    }
    mode_ = next;
    return mode_ == GuardMode::Commanded ? last_ : hold_;
}

}  // namespace stride::actuation
