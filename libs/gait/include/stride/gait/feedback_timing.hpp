// Fused angle deviation timing feedback (fused-angle paper §V-D, eq. 15-17): the mean-filtered
// fused roll deviation, weighted by a saturated phase-dependent sine (eq. 15) and passed through a
// smooth deadband, speeds up (K_su) or slows down (K_sd) the gait frequency (eq. 16), which is then
// limited (eq. 17). The gait advances its phase with the result by eq. (7).
//
// Direction (phase convention of feedback_types.hpp, right support for mu in (0, pi)): leaning
// towards the swing leg (left while on the right foot, d_phi < 0) gives e_Tx > 0 and a faster
// step; leaning out over the support foot (d_phi > 0 on the right foot) slows the step down.
#pragma once

#include "stride/gait/feedback_types.hpp"
#include "stride/math/filters.hpp"

namespace stride::gait {

/// Defaults from the tuned xs1 config (K_su 5, K_sd 10.3, K_tw 1.4, deadband 0.02 rad); mean
/// filter 0.1 s (shared N = 10 at 100 Hz upstream), mu_ds 0.6 rad, f_max 3.2 steps/s (xs0).
/// Upstream applies this only if `cmdUseCLTiming` is set as well as the enable flag; here `enabled`
/// alone decides.
struct TimingFeedbackParams {
    bool enabled = true;
    double mean_filter_s = 0.1;
    double weight_factor = 1.4;             ///< K_tw >= 1 (values < 1 are treated as 1)
    double double_support_phase_rad = 0.6;  ///< mu_ds
    double deadband_rad = 0.02;
    double gain_speed_up = 5.0;          ///< K_su, (steps/s) per rad
    double gain_slow_down = 10.3;        ///< K_sd, (steps/s) per rad
    double min_frequency_steps_s = 0.0;  ///< eq. (17) lower limit
    double max_frequency_steps_s = 3.2;  ///< f_max

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "eq. (15)-(17)");
        v.param("mean_filter_s", mean_filter_s, {0.0, 10.0}, "s", "");
        v.param("weight_factor", weight_factor, {1.0, 100.0}, "", "K_tw");
        v.param("double_support_phase_rad", double_support_phase_rad, {0.0, 3.2}, "rad", "mu_ds");
        v.param("deadband_rad", deadband_rad, {0.0, 1.0}, "rad", "");
        v.param("gain_speed_up", gain_speed_up, {0.0, 1000.0}, "steps/s/rad", "K_su");
        v.param("gain_slow_down", gain_slow_down, {0.0, 1000.0}, "steps/s/rad", "K_sd");
        v.param("min_frequency_steps_s", min_frequency_steps_s, {0.0, 10.0}, "steps/s", "");
        v.param("max_frequency_steps_s", max_frequency_steps_s, {0.1, 10.0}, "steps/s", "f_max");
    }
};

struct TimingFeedbackOutput {
    double weight = 0.0;                   ///< coerce(-K_tw sin(mu - mu_ds/2), -1, 1)
    double weighted_deviation_rad = 0.0;   ///< d_phi-hat of eq. (15)
    double e_tx_rad = 0.0;                 ///< after the smooth deadband
    double frequency_steps_s = 0.0;        ///< f_g of eq. (17)
    double frequency_delta_steps_s = 0.0;  ///< f_g - f_n; exactly 0 when disabled
};

class TimingFeedback {
  public:
    /// nominal_dt_s converts mean_filter_s to samples. Throws std::invalid_argument if <= 0.
    TimingFeedback(const TimingFeedbackParams& p, double nominal_dt_s);

    /// roll_deviation_rad: d_phi this cycle; mu: current gait phase; nominal_frequency: f_n.
    /// Disabled: frequency = f_n and delta = 0 (no clamping either).
    TimingFeedbackOutput update(double roll_deviation_rad, double mu,
                                double nominal_frequency_steps_s);
    const TimingFeedbackOutput& output() const { return out_; }
    void reset();
    const TimingFeedbackParams& params() const { return p_; }

    /// eq. (15)-(17) on an already mean-filtered deviation (stateless).
    static TimingFeedbackOutput evaluate(const TimingFeedbackParams& p, double filtered_roll_rad,
                                         double mu, double nominal_frequency_steps_s);

  private:
    TimingFeedbackParams p_;
    math::MeanFilter roll_;
    TimingFeedbackOutput out_;
};

}  // namespace stride::gait
