#pragma once
// walking_control's settings of the CPG controllers (cpg, halt: walking::KidWalkingParams) from the
// walking_control section of config/processes.yaml: every key optional, defaulting to the library's
// value (cpg -> gait::CpgParams, command_map -> gait::MetricCommandMapParams, step_plan ->
// planning::StepPlanFollowerParams, feedback -> feedback_config.hpp, startup_blend_s and
// acceleration_filter_s -> gait::JointCommandParams); unknown keys are rejected
// (Config::finish).

#include "stride/common/config.hpp"
#include "stride/walking/kid_walking.hpp"

namespace stride::walking_control {

/// Reads them from the walking_control section; `walk_enabled` false for the controller `halt`.
walking::KidWalkingParams cpgControlSettings(const common::Config& section, bool walk_enabled);

}  // namespace stride::walking_control
