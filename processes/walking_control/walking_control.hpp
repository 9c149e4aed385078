#pragma once
// walking_control as a hostable process (stride::node::Process): EST_STATE, WALK_CMD, STEP_PLAN
// -> JOINT_CMD, GAIT_STATE. The controller (walking_control.controller) is one Process class each:
// cpg and halt (walking_control.cpp), pd_gravity (pd_gravity.hpp).

#include "stride/node/process.hpp"

namespace stride::walking_control {

// Loads and checks walking_control's configuration and the robot; the factory builds the
// configured controller.
node::ProcessSpec walkingControlSpec(const node::ProcessArgs& args);

}  // namespace stride::walking_control
