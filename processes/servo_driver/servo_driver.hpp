#pragma once
// servo_driver as a hostable process (stride::node::Process): JOINT_CMD -> SERVO_CMD through the
// command guard; SERVO_STATE -> JOINT_STATE. See servo_driver.cpp.

#include "stride/actuation/actuator_control.hpp"
#include "stride/actuation/command_guard.hpp"
#include "stride/node/process.hpp"

namespace stride::processes {

// servo_driver's section (besides rate_hz, tick_on and the actuator_groups list): the command
// guard's keys at the top, `torque:` its torque-command limits, `actuator:` the eq. (3) servo
// model of every joint (each actuator_groups entry overrides it for its joints).
struct ServoDriverParams {
    actuation::CommandGuardParams guard;
    actuation::ActuatorParams actuator;
    template <class V>
    void describe(V& v) {
        guard.describe(v);
        v.section("actuator", actuator);
    }
};

// Loads and checks servo_driver's configuration and the robot; the factory builds the driver.
node::ProcessSpec servoDriverSpec(const node::ProcessArgs& args);

}  // namespace stride::processes
