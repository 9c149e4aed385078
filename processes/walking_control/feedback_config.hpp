#pragma once
// walking_control.feedback.* (config/processes.yaml) -> gait::FusedAngleFeedbackParams: one
// subsection per mechanism of the fused-angle paper §V, each with its own enable flag; every key is
// optional and defaults to the library's value, unknown keys are rejected (Config::finish).

#include "stride/common/config.hpp"
#include "stride/gait/feedback_pipeline.hpp"

namespace stride::walking_control {

/// `feedback` is the walking_control.feedback section. actions.gains lists the nonzero entries of
/// K_a (eq. 9) by action and feedback term, e.g. `arm_angle_sag: {p_sag: 2.1, d_sag: 2.4}`; when
/// present it replaces the built-in matrix. actions.disabled lists actions switched off.
gait::FusedAngleFeedbackParams feedbackParams(const common::Config& feedback);

}  // namespace stride::walking_control
