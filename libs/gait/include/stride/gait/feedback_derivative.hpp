// Fused angle deviation derivative feedback (fused-angle paper §V-B): weighted line of best fit
// (WLBF) derivative filter over timestamped deviations -> smooth deadband (eq. 11) -> gain K_d,
// giving e_Dx (lateral, from d_phi) and e_Dy (sagittal, from d_theta), in rad/s.
#pragma once

#include "stride/gait/feedback_types.hpp"
#include "stride/math/filters.hpp"

namespace stride::gait {

/// Defaults: WLBF window 0.35 s (upstream 35 samples at 100 Hz); deadband 0.08 rad/s and gain 0.2
/// on both axes from the tuned xs1 config (code/xs0: no deadband, gain 1).
struct DerivativeFeedbackParams {
    bool enabled = true;
    double wlbf_window_s = 0.35;
    double deadband_lat_rad_s = 0.08;
    double deadband_sag_rad_s = 0.08;
    double gain_lat = 0.2;
    double gain_sag = 0.2;

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "e_D: WLBF slope");
        v.param("wlbf_window_s", wlbf_window_s, {0.0, 10.0}, "s", "line fit window");
        v.param("deadband_lat_rad_s", deadband_lat_rad_s, {0.0, 10.0}, "rad/s", "");
        v.param("deadband_sag_rad_s", deadband_sag_rad_s, {0.0, 10.0}, "rad/s", "");
        v.param("gain_lat", gain_lat, {-100.0, 100.0}, "", "");
        v.param("gain_sag", gain_sag, {-100.0, 100.0}, "", "");
    }
};

class DerivativeFeedback {
  public:
    /// nominal_dt_s converts the window to a sample count. Throws std::invalid_argument if <= 0.
    DerivativeFeedback(const DerivativeFeedbackParams& p, double nominal_dt_s);

    /// Feeds the deviation measured at time t_s with confidence weight (>= 0, e.g. lower around
    /// foot strike) and returns (e_Dx, e_Dy); exactly zero when disabled.
    AxisPair update(const FusedDeviation& d, double t_s, double weight = 1.0);
    AxisPair output() const { return out_; }
    /// WLBF slopes (smoothed d_phi', d_theta') before deadband and gain, rad/s.
    AxisPair slopes() const { return {roll_.slope(), pitch_.slope()}; }
    void reset();
    const DerivativeFeedbackParams& params() const { return p_; }

  private:
    DerivativeFeedbackParams p_;
    math::WlbfFilter roll_, pitch_;
    AxisPair out_;
};

}  // namespace stride::gait
