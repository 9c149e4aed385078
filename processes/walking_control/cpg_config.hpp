#pragma once
// walking_control's settings of the CPG controllers (cpg, halt) from the walking_control section
// of config/processes.yaml: every key optional, defaulting to the library's value (cpg ->
// gait::CpgParams, command_map -> gait::MetricCommandMapParams, step_plan ->
// planning::StepPlanFollowerParams, feedback -> feedback_config.hpp, startup_blend_s and
// acceleration_filter_s -> gait::JointCommandParams); unknown keys are rejected
// (Config::finish).

#include "stride/common/config.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/feedback_pipeline.hpp"
#include "stride/gait/joint_command.hpp"
#include "stride/planning/step_plan_follower.hpp"

namespace stride::walking_control {

/// walking_control's settings for the CPG (controllers cpg and halt).
struct CpgControlSettings {
    bool walk_enabled = true;  // false: controller `halt`, the CPG never walks
    bool use_feedforward = true;
    bool feedforward_torques = true;
    double command_timeout_s = 0.5;
    gait::JointCommandParams joint_command;  // start-up blend, differentiation
    gait::CpgParams cpg;
    gait::MetricCommandMapParams map;
    bool feedback_enabled = false;
    gait::FusedAngleFeedbackParams feedback;
    bool step_plan_enabled = false;
    bool step_plan_turning = true;
    planning::StepPlanFollowerParams step_plan;
};

/// Reads them from the walking_control section; `walk_enabled` false for the controller `halt`.
CpgControlSettings cpgControlSettings(const common::Config& section, bool walk_enabled);

}  // namespace stride::walking_control
