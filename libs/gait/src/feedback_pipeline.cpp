#include "stride/gait/feedback_pipeline.hpp"

namespace stride::gait {

FusedAngleFeedback::FusedAngleFeedback(const FusedAngleFeedbackParams& p, double nominal_dt_s)
    : p_(p),
      limit_cycle_(p.limit_cycle),
      proportional_(p.proportional, nominal_dt_s),
      derivative_(p.derivative, nominal_dt_s),
      integral_(p.integral, nominal_dt_s),
      mixer_(p.actions),
      timing_(p.timing, nominal_dt_s),
      virtual_slope_(p.virtual_slope),
      excitation_(p.excitation) {}

const FusedAngleFeedbackOutput& FusedAngleFeedback::update(const FusedAngleFeedbackInput& in) {
    const double mu = in.gait_phase_rad;
    out_.deviation = limit_cycle_.deviation(in.fused_roll_rad, in.fused_pitch_rad, mu);
    if (p_.limit_cycle.include_gait_lean) out_.deviation.pitch_rad -= in.gait_lean_pitch_rad;
    out_.e.p = proportional_.update(out_.deviation);
    out_.e.d = derivative_.update(out_.deviation, in.t_s, in.derivative_weight);
    out_.e.i = integral_.update(out_.deviation, in.dt_s, in.walking);
    out_.actions = mixer_.compute(out_.e);
    out_.excitation_u = excitation_.update(in.dt_s, in.steady_walking);
    excitation_.apply(out_.actions);
    out_.pose_offsets = toPoseOffsets(out_.actions);
    out_.support_fade_left = supportFootFade(Leg::Left, mu, p_.support_fade);
    out_.support_fade_right = supportFootFade(Leg::Right, mu, p_.support_fade);
    out_.timing = timing_.update(out_.deviation.roll_rad, mu, in.nominal_frequency_steps_s);
    out_.virtual_slope = virtual_slope_.update(out_.deviation.pitch_rad, in.gcv_x);
    return out_;
}

void FusedAngleFeedback::reset() {
    proportional_.reset();
    derivative_.reset();
    integral_.reset();
    timing_.reset();
    out_ = {};
}

}  // namespace stride::gait
