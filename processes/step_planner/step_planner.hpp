#pragma once
// step_planner as a hostable process (stride::node::Process): EST_STATE, GAIT_STATE, WALK_CMD and
// NAV_GOAL -> STEP_PLAN over stride::planning::DcmStepPlanner. See step_planner.cpp.

#include "stride/node/process.hpp"

namespace stride::processes {

// Loads and checks step_planner's configuration; the factory builds the planner process.
node::ProcessSpec stepPlannerSpec(const node::ProcessArgs& args);

}  // namespace stride::processes
