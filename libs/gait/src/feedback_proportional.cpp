#include "stride/gait/feedback_proportional.hpp"

#include "stride/math/smooth.hpp"

namespace stride::gait {

ProportionalFeedback::ProportionalFeedback(const ProportionalFeedbackParams& p, double nominal_dt_s)
    : p_(p),
      roll_(math::samplesForDuration(p.mean_filter_s, nominal_dt_s)),
      pitch_(math::samplesForDuration(p.mean_filter_s, nominal_dt_s)) {}

AxisPair ProportionalFeedback::update(const FusedDeviation& d) {
    const double r = roll_.add(d.roll_rad);
    const double q = pitch_.add(d.pitch_rad);
    if (!p_.enabled) {
        out_ = {};
        return out_;
    }
    out_.lat = p_.gain_lat * math::smoothDeadband(r, p_.deadband_lat_rad);
    out_.sag = p_.gain_sag * math::smoothDeadband(q, p_.deadband_sag_rad);
    return out_;
}

void ProportionalFeedback::reset() {
    roll_.reset();
    pitch_.reset();
    out_ = {};
}

}  // namespace stride::gait
