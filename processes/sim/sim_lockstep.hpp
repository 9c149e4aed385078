#pragma once
// The simulator process itself (sim_process.cpp): the world behind LCM, in lockstep the group's
// clock master. simSpec (sim_config.cpp) reads its settings and builds it.

#include <memory>
#include <string>
#include <vector>

#include "stride/common/lockstep_barrier.hpp"
#include "stride/node/process.hpp"
#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

namespace stride::processes {

struct SimSettings {
    int sensor_every_steps = 1;
    int truth_every_steps = 1;
    std::vector<std::string> participants;
    common::LockstepParams lockstep;
    double startup_timeout_s = 30.0;
    double max_time_s = 0.0;  // > 0: exit after this much simulated time
    // Lockstep pace: > 0 caps simulated time at this multiple of the wall clock (1.0 for an
    // operator at the wheel: teleop's seconds are the robot's); 0 runs as fast as the group can.
    double max_real_time_factor = 0.0;
};

std::unique_ptr<node::Process> makeSim(node::Node& n, const sim::WorldParams& wp,
                                       const sim::RobotConfig& robot, const SimSettings& s);

}  // namespace stride::processes
