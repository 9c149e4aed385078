// Fused angle deviation integral feedback (fused-angle paper §V-C): exponentially weighted
// integrator (eq. 12-14) -> mean filter -> gain K_i, giving e_Ix (lateral, from d_phi) and e_Iy
// (sagittal, from d_theta), in rad·s.
//
// Unlike upstream (integrator dT never set, hence a per-cycle sum and a hidden 1e-3 gain), the
// integrator weights each sample by the real time step: e_I has units rad·s and does not change
// with the control rate. Upstream per-cycle gains g at 100 Hz correspond to 0.1 g here.
#pragma once

#include "stride/gait/feedback_types.hpp"
#include "stride/math/filters.hpp"

namespace stride::gait {

/// Defaults: half-life 5 s (code/xs0; xs1 8 s), no output mean filter (upstream filterN = 1),
/// unit gains; integrate while the output is used, freeze 0.1 s after it stops being used, decay
/// (integrate zero) after 20 s unused (upstream timeToFreeze / timeToDecay).
struct IntegralFeedbackParams {
    bool enabled = true;
    double half_life_s = 5.0;
    double mean_filter_s = 0.0;
    double gain_lat = 1.0;
    double gain_sag = 1.0;
    double freeze_after_s = 0.1;
    double decay_after_s = 20.0;

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "e_I, eq. (12)-(14)");
        v.param("half_life_s", half_life_s, {0.0, 1e6}, "s", "EW integrator half-life");
        v.param("mean_filter_s", mean_filter_s, {0.0, 10.0}, "s", "");
        v.param("gain_lat", gain_lat, {-100.0, 100.0}, "", "");
        v.param("gain_sag", gain_sag, {-100.0, 100.0}, "", "");
        v.param("freeze_after_s", freeze_after_s, {0.0, 60.0}, "s", "");
        v.param("decay_after_s", decay_after_s, {0.0, 1e6}, "s", "");
    }
};

class IntegralFeedback {
  public:
    /// nominal_dt_s converts mean_filter_s to samples. Throws std::invalid_argument if <= 0.
    IntegralFeedback(const IntegralFeedbackParams& p, double nominal_dt_s);

    /// Integrates the deviation over dt_s (the real time step). `in_use`: whether the gait is
    /// currently applying the integral actions (e.g. walking); see the params for freeze/decay.
    /// Returns (e_Ix, e_Iy); exactly zero when disabled (the integrators then hold their value).
    AxisPair update(const FusedDeviation& d, double dt_s, bool in_use = true);
    AxisPair output() const { return out_; }
    /// Raw integrator states (rad·s).
    AxisPair integrals() const { return {roll_.value(), pitch_.value()}; }
    /// Sets the integrator states (e.g. 0 after the gait saved them into its halt pose).
    void resetIntegrals(AxisPair value = {});
    void reset();
    const IntegralFeedbackParams& params() const { return p_; }

  private:
    IntegralFeedbackParams p_;
    math::EwIntegrator roll_, pitch_;
    math::MeanFilter roll_mean_, pitch_mean_;
    double unused_s_ = 0.0;
    AxisPair out_;
};

}  // namespace stride::gait
