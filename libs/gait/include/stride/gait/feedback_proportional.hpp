// Fused angle deviation proportional feedback (fused-angle paper §V-A): mean filter -> smooth
// deadband (eq. 11) -> gain K_p, giving e_Px (lateral, from d_phi) and e_Py (sagittal, d_theta).
#pragma once

#include <cstddef>

#include "stride/gait/feedback_types.hpp"
#include "stride/math/filters.hpp"

namespace stride::gait {

/// Defaults: mean filter 0.1 s (upstream 10 samples at 100 Hz), deadband radii of the tuned xs1
/// config (lateral 0.02 rad, sagittal 0.035 rad), unit gains (the per-action gains live in K_a).
struct ProportionalFeedbackParams {
    bool enabled = true;
    double mean_filter_s = 0.1;
    double deadband_lat_rad = 0.02;
    double deadband_sag_rad = 0.035;
    double gain_lat = 1.0;
    double gain_sag = 1.0;

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "e_P, eq. (11)");
        v.param("mean_filter_s", mean_filter_s, {0.0, 10.0}, "s", "mean filter window");
        v.param("deadband_lat_rad", deadband_lat_rad, {0.0, 1.0}, "rad", "smooth deadband");
        v.param("deadband_sag_rad", deadband_sag_rad, {0.0, 1.0}, "rad", "smooth deadband");
        v.param("gain_lat", gain_lat, {-100.0, 100.0}, "", "");
        v.param("gain_sag", gain_sag, {-100.0, 100.0}, "", "");
    }
};

class ProportionalFeedback {
  public:
    /// nominal_dt_s: control period, converts mean_filter_s to samples. Throws
    /// std::invalid_argument if nominal_dt_s <= 0.
    ProportionalFeedback(const ProportionalFeedbackParams& p, double nominal_dt_s);

    /// Feeds one deviation sample and returns (e_Px, e_Py); exactly zero when disabled (the
    /// filters keep running so enabling later does not start from stale data).
    AxisPair update(const FusedDeviation& d);
    AxisPair output() const { return out_; }
    /// Mean-filtered deviations before deadband and gain.
    AxisPair filtered() const { return {roll_.mean(), pitch_.mean()}; }
    void reset();
    const ProportionalFeedbackParams& params() const { return p_; }

  private:
    ProportionalFeedbackParams p_;
    math::MeanFilter roll_, pitch_;
    AxisPair out_;
};

}  // namespace stride::gait
