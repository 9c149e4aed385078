#include "stride/gait/feedback_derivative.hpp"

#include "stride/math/smooth.hpp"

namespace stride::gait {

DerivativeFeedback::DerivativeFeedback(const DerivativeFeedbackParams& p, double nominal_dt_s)
    : p_(p),
      roll_(math::samplesForDuration(p.wlbf_window_s, nominal_dt_s)),
      pitch_(math::samplesForDuration(p.wlbf_window_s, nominal_dt_s)) {}

AxisPair DerivativeFeedback::update(const FusedDeviation& d, double t_s, double weight) {
    roll_.add(t_s, d.roll_rad, weight);
    pitch_.add(t_s, d.pitch_rad, weight);
    if (!p_.enabled) {
        out_ = {};
        return out_;
    }
    out_.lat = p_.gain_lat * math::smoothDeadband(roll_.slope(), p_.deadband_lat_rad_s);
    out_.sag = p_.gain_sag * math::smoothDeadband(pitch_.slope(), p_.deadband_sag_rad_s);
    return out_;
}

void DerivativeFeedback::reset() {
    roll_.reset();
    pitch_.reset();
    out_ = {};
}

}  // namespace stride::gait
