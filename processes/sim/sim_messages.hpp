#pragma once
// sim's LCM messages (sim_process.cpp's wire side): the world's readings encoded as SERVO_STATE,
// IMU, SIM_TRUTH and SIM_CLOCK; SERVO_CMD decoded to servo commands; SIM_CONTROL applied to the
// world.

#include <stride/imu_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

namespace stride::processes {

// A non-zero random id for this simulator run (SIM_CLOCK.session).
int64_t newSession();
// The world's physics step in µs (SIM_CLOCK.step_us).
int64_t stepUs(const sim::World& world);
sim_clock_t clockMessage(const sim::World& world, int64_t now_us, int64_t session, bool lockstep,
                         bool paused, double real_time_factor);

servo_state_t servoStateMessage(const sim::World& world, int64_t now_us, double battery_v);
imu_t imuMessage(const sim::World& world, int64_t now_us);
sim_truth_t truthMessage(const sim::World& world, int64_t now_us);

// SERVO_CMD (checked by node::checkServoCmd) as one command per world joint. "" or the reject
// reason: unknown_joint, missing_joint.
std::string servoCommands(const sim::World& world, const servo_cmd_t& m,
                          std::vector<sim::ServoCommand>& out);

// SIM_CONTROL (checked by node::checkSimControl) applied to the world; PAUSE / RESUME set
// `paused`. "" or the reject reason: unknown_command, refused (the world threw; printed).
std::string applySimControl(sim::World& world, const sim::RobotConfig& robot,
                            const sim_control_t& m, bool& paused);

}  // namespace stride::processes
