// The complete fused angle feedback pipeline of Fig. 4 (fused-angle paper §V): limit cycle ->
// deviations -> P / D / I -> e (eq. 8) -> u_a = K_a e (eq. 9) -> pose offsets, plus timing
// feedback (eq. 15-17), virtual slope (§V-E), the support foot fade and, for the tuning of §VI, an
// excitation added to one activation. A convenience composition
// of the individual mechanisms for the gait; each part is usable (and tested) on its own.
#pragma once

#include "stride/gait/feedback_actions.hpp"
#include "stride/gait/feedback_derivative.hpp"
#include "stride/gait/feedback_excitation.hpp"
#include "stride/gait/feedback_integral.hpp"
#include "stride/gait/feedback_limit_cycle.hpp"
#include "stride/gait/feedback_proportional.hpp"
#include "stride/gait/feedback_timing.hpp"
#include "stride/gait/feedback_virtual_slope.hpp"

namespace stride::gait {

struct FusedAngleFeedbackParams {
    LimitCycleParams limit_cycle;
    ProportionalFeedbackParams proportional;
    DerivativeFeedbackParams derivative;
    IntegralFeedbackParams integral;
    CorrectiveActionParams actions;
    SupportFootFadeParams support_fade;
    TimingFeedbackParams timing;
    VirtualSlopeParams virtual_slope;
    ActionExcitationParams excitation;  ///< §VI tuning only (off by default)
};

struct FusedAngleFeedbackInput {
    double t_s = 0.0;                        ///< time of the fused angle estimate
    double dt_s = 0.0;                       ///< real time step since the previous call
    double fused_roll_rad = 0.0;             ///< phi_B
    double fused_pitch_rad = 0.0;            ///< theta_B
    double gait_phase_rad = 0.0;             ///< mu
    double gcv_x = 0.0;                      ///< sagittal gait command velocity (dimensionless)
    double nominal_frequency_steps_s = 0.0;  ///< f_n
    bool walking = true;               ///< whether the gait applies the actions (integral freeze)
    double derivative_weight = 1.0;    ///< WLBF confidence of this sample
    bool steady_walking = false;       ///< blended-in gait (runs the excitation clock)
    double gait_lean_pitch_rad = 0.0;  ///< CpgOutput::lean_pitch_rad (LimitCycleParams)
};

struct FusedAngleFeedbackOutput {
    FusedDeviation deviation;
    FusedFeedbackVector e;
    CorrectiveActions actions;
    CorrectivePoseOffsets pose_offsets;
    double support_fade_left = 0.0, support_fade_right = 0.0;
    TimingFeedbackOutput timing;
    VirtualSlopeOutput virtual_slope;
    double excitation_u = 0.0;  ///< included in actions.u of the excited action
};

class FusedAngleFeedback {
  public:
    /// nominal_dt_s: control period (filter lengths are given in seconds). Throws
    /// std::invalid_argument if <= 0.
    FusedAngleFeedback(const FusedAngleFeedbackParams& p, double nominal_dt_s);

    const FusedAngleFeedbackOutput& update(const FusedAngleFeedbackInput& in);
    const FusedAngleFeedbackOutput& output() const { return out_; }
    void reset();

    const ExpectedLimitCycle& limitCycle() const { return limit_cycle_; }
    IntegralFeedback& integral() { return integral_; }
    CorrectiveActionMixer& mixer() { return mixer_; }

  private:
    FusedAngleFeedbackParams p_;
    ExpectedLimitCycle limit_cycle_;
    ProportionalFeedback proportional_;
    DerivativeFeedback derivative_;
    IntegralFeedback integral_;
    CorrectiveActionMixer mixer_;
    TimingFeedback timing_;
    VirtualSlope virtual_slope_;
    ActionExcitation excitation_;
    FusedAngleFeedbackOutput out_;
};

}  // namespace stride::gait
