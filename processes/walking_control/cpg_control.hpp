#pragma once
// walking_control's controllers `cpg` and `halt` (a stride::node::Process each) over the kid
// walking pipeline (stride::walking::KidWalking, libs/walking): the CPG of the fused-angle paper
// §III-C on WALK_CMD, with the fused angle feedback (§V) and the step plan follower when enabled;
// its joint pose blended in from the power-on pose and differentiated, feed-forward torques from
// the single support models (§III-A). `halt`: the same, never walking.

#include <string>

#include "cpg_config.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/walking/kid_walking.hpp"
#include "walking_control.hpp"

namespace stride::walking_control {

/// Loads the kid robot's model (throws common::ConfigError unless robot.yaml has the kid's 18
/// joints in its order); the factory builds the controller `controller` (cpg or halt).
ProcessFactory cpgControlFactory(const node::RobotInfo& robot,
                                 const walking::KidWalkingParams& settings,
                                 const std::string& controller);

}  // namespace stride::walking_control
