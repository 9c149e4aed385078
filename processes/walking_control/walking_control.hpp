#pragma once
// walking_control as a hostable process (stride::node::Process): EST_STATE, WALK_CMD, STEP_PLAN
// -> JOINT_CMD, GAIT_STATE. The controller (walking_control.controller) is one Process class each:
// cpg and halt (cpg_control.hpp), pd_gravity (pd_gravity.hpp).

#include <functional>
#include <memory>

#include "stride/node/process.hpp"

namespace stride::walking_control {

/// A controller's factory: its Process on the node it is given.
using ProcessFactory = std::function<std::unique_ptr<node::Process>(node::Node&)>;

// Loads and checks walking_control's configuration and the robot; the factory builds the
// configured controller.
node::ProcessSpec walkingControlSpec(const node::ProcessArgs& args);

}  // namespace stride::walking_control
