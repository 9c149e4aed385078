#pragma once
// sim as a hostable process (stride::node::Process, and in lockstep the node::ClockMaster): the
// Bullet simulator below the servo bus. See sim_process.cpp.

#include <cstdint>

#include "stride/node/process.hpp"

namespace stride::processes {

// The simulator's own command-line options.
struct SimCommandLine {
    uint64_t seed = 1;        // IMU noise seed
    double max_time_s = 0.0;  // > 0: end the run after this much simulated time
};
void addSimOptions(CLI::App& app, SimCommandLine& cl);

// Loads and checks sim's configuration and the robot; the factory builds the simulator.
node::ProcessSpec simSpec(const node::ProcessArgs& args, const SimCommandLine& cl);

}  // namespace stride::processes
