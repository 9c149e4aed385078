#include "stride/gait/feedback_integral.hpp"

#include <cmath>

namespace stride::gait {

IntegralFeedback::IntegralFeedback(const IntegralFeedbackParams& p, double nominal_dt_s)
    : p_(p),
      roll_(p.half_life_s),
      pitch_(p.half_life_s),
      roll_mean_(math::samplesForDuration(p.mean_filter_s, nominal_dt_s)),
      pitch_mean_(math::samplesForDuration(p.mean_filter_s, nominal_dt_s)) {}

AxisPair IntegralFeedback::update(const FusedDeviation& d, double dt_s, bool in_use) {
    if (!p_.enabled) {
        out_ = {};
        return out_;
    }
    if (!std::isfinite(dt_s) || dt_s <= 0.0) return out_;
    unused_s_ = in_use ? 0.0 : unused_s_ + dt_s;
    if (unused_s_ <= p_.freeze_after_s) {
        roll_.update(d.roll_rad, dt_s);
        pitch_.update(d.pitch_rad, dt_s);
    } else if (unused_s_ > p_.decay_after_s) {
        roll_.decay(dt_s);
        pitch_.decay(dt_s);
    }  // else frozen: hold the learnt offsets while briefly not walking
    out_.lat = p_.gain_lat * roll_mean_.add(roll_.value());
    out_.sag = p_.gain_sag * pitch_mean_.add(pitch_.value());
    return out_;
}

void IntegralFeedback::resetIntegrals(AxisPair value) {
    roll_.reset(value.lat);
    pitch_.reset(value.sag);
    roll_mean_.reset();
    pitch_mean_.reset();
}

void IntegralFeedback::reset() {
    resetIntegrals();
    unused_s_ = 0.0;
    out_ = {};
}

}  // namespace stride::gait
