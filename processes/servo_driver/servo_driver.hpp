#pragma once
// servo_driver as a hostable process (stride::node::Process): JOINT_CMD -> SERVO_CMD through the
// command guard; SERVO_STATE -> JOINT_STATE. See servo_driver.cpp.

#include "stride/node/process.hpp"

namespace stride::processes {

// Loads and checks servo_driver's configuration and the robot; the factory builds the driver.
node::ProcessSpec servoDriverSpec(const node::ProcessArgs& args);

}  // namespace stride::processes
