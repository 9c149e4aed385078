#include "stride/gait/feedback_timing.hpp"

#include <algorithm>
#include <cmath>

#include "stride/math/smooth.hpp"

namespace stride::gait {

TimingFeedback::TimingFeedback(const TimingFeedbackParams& p, double nominal_dt_s)
    : p_(p), roll_(math::samplesForDuration(p.mean_filter_s, nominal_dt_s)) {}

TimingFeedbackOutput TimingFeedback::evaluate(const TimingFeedbackParams& p, double filtered_roll,
                                              double mu, double f_n) {
    TimingFeedbackOutput o;
    if (!p.enabled) {
        o.frequency_steps_s = f_n;
        return o;
    }
    const double k_tw = std::max(p.weight_factor, 1.0);
    o.weight = math::coerce(-k_tw * std::sin(mu - 0.5 * p.double_support_phase_rad), -1.0, 1.0);
    o.weighted_deviation_rad = filtered_roll * o.weight;  // eq. (15)
    o.e_tx_rad = math::smoothDeadband(o.weighted_deviation_rad, p.deadband_rad);
    const double f = f_n + (o.e_tx_rad >= 0.0 ? p.gain_speed_up : p.gain_slow_down) * o.e_tx_rad;
    const double hi = std::max(p.max_frequency_steps_s, p.min_frequency_steps_s);
    o.frequency_steps_s = math::coerce(f, p.min_frequency_steps_s, hi);  // eq. (16)-(17)
    o.frequency_delta_steps_s = o.frequency_steps_s - f_n;
    return o;
}

TimingFeedbackOutput TimingFeedback::update(double roll_deviation_rad, double mu, double f_n) {
    const double r = roll_.add(roll_deviation_rad);
    out_ = evaluate(p_, r, mu, f_n);
    return out_;
}

void TimingFeedback::reset() {
    roll_.reset();
    out_ = {};
}

}  // namespace stride::gait
