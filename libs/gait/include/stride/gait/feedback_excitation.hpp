// Corrective action excitation for the LQR tuning of the fused-angle paper §VI: while the robot
// walks on the spot, a multi-frequency signal (stride::math::MultisineExcitation) is added to one
// corrective action's activation u_a, so that the response of the fused pitch deviation d_theta to
// u can be identified (eq. 18). The signal has its own clock that runs only while the gait walks
// steadily, so every run excites the same stretch of the signal from the same smooth ramp-in.
#pragma once

#include "stride/gait/feedback_actions.hpp"
#include "stride/math/sysid.hpp"

namespace stride::gait {

struct ActionExcitationParams {
    bool enabled = false;
    CorrectiveAction action = CorrectiveAction::ArmAngleSag;
    double start_after_s = 2.0;  ///< of steady walking, so the gait has settled first
    math::MultisineParams signal;

    /// walking_control.feedback.excitation; the signal's keys sit in the same section. `action`
    /// is read by name (gait::name) in walking_control's feedback_config.
    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "add the excitation (section VI tuning)");
        v.param("start_after_s", start_after_s, {0.0, 600.0}, "s", "of steady walking");
        signal.describe(v);
    }
};

class ActionExcitation {
  public:
    /// Throws std::invalid_argument on bad signal parameters (MultisineExcitation) or a negative
    /// start_after_s.
    explicit ActionExcitation(const ActionExcitationParams& p = {});

    /// Advances the excitation clock by dt_s while `active` (steady walking) and returns the
    /// excitation u (0 when disabled, inactive or before start_after_s).
    double update(double dt_s, bool active);
    /// Adds the current excitation to its action's activation.
    void apply(CorrectiveActions& u) const;

    double value() const { return value_; }
    const ActionExcitationParams& params() const { return p_; }

  private:
    ActionExcitationParams p_;
    math::MultisineExcitation signal_;
    double active_s_ = 0.0;
    double value_ = 0.0;
};

}  // namespace stride::gait
