#include "stride/gait/feedback_excitation.hpp"

#include <stdexcept>
#include <string>

namespace stride::gait {

ActionExcitation::ActionExcitation(const ActionExcitationParams& p) : p_(p), signal_(p.signal) {
    if (!(p.start_after_s >= 0.0))
        throw std::invalid_argument("ActionExcitation: start_after_s must be >= 0, got " +
                                    std::to_string(p.start_after_s));
}

double ActionExcitation::update(double dt_s, bool active) {
    value_ = 0.0;
    if (!p_.enabled || !active || !(dt_s > 0.0)) return value_;
    active_s_ += dt_s;
    if (active_s_ < p_.start_after_s) return value_;
    value_ = signal_.value(active_s_ - p_.start_after_s);
    return value_;
}

void ActionExcitation::apply(CorrectiveActions& u) const {
    if (p_.enabled) u[p_.action] += value_;
}

}  // namespace stride::gait
