#include "stride/hzd/stance_tracker.hpp"

#include <stdexcept>
#include <string>

namespace stride::hzd {

StanceTracker::StanceTracker(const model::RobotModel& model, const BipedRoles& roles,
                             const ReferenceGait& reference, const SoleGeometry& sole,
                             const StanceTrackerParams& params)
    : model_(model), roles_(roles), ref_(reference), sole_(sole), params_(params) {}

void StanceTracker::begin(common::Side s, double t_s, StanceSwitch cause) {
    out_.stance = s;
    out_.step_started = true;
    out_.cause = cause;
    step_start_s_ = t_s;
    if (cause != StanceSwitch::kStart) ++out_.steps;
}

const StanceTracker::Output& StanceTracker::step(const Input& in) {
    if (in.q.size() != model_.numDofs())
        throw std::invalid_argument("StanceTracker: q has " + std::to_string(in.q.size()) +
                                    " entries, the model " + std::to_string(model_.numDofs()));
    out_.step_started = false;
    out_.cause = StanceSwitch::kNone;
    if (!started_) {
        started_ = true;
        out_.steps = 0;
        common::Side s = in.estimator_stance;
        if (in.contact_left && in.contact_right) {
            // Both feet down: walking forward, the front foot (the smaller θ, eq. 8: its hip is
            // behind it) has just landed and is the new stance foot.
            s = roles_.theta(common::Side::kLeft, in.q) <= roles_.theta(common::Side::kRight, in.q)
                    ? common::Side::kLeft
                    : common::Side::kRight;
        }
        begin(s, in.t_s, StanceSwitch::kStart);
        last_estimator_ = in.estimator_stance;
    }
    const StanceRoles* r = &roles_.roles(out_.stance);
    out_.theta = r->theta_coeff.dot(in.q);
    out_.swing_corner_heights_m =
        swingCornerHeights(model_, in.q, r->swing_foot_link, r->stance_foot_link, sole_);
    const bool may_switch =
        !out_.step_started && in.t_s - step_start_s_ >= params_.min_step_duration_s;
    const bool estimator_switched =
        in.estimator_stance != last_estimator_ && in.estimator_stance != out_.stance;
    last_estimator_ = in.estimator_stance;
    if (may_switch) {
        if (out_.theta > ref_.thetaMid() &&
            out_.swing_corner_heights_m.minCoeff() <= params_.touchdown_height_m) {
            begin(common::opposite(out_.stance), in.t_s, StanceSwitch::kTouchdown);
        } else if (estimator_switched) {
            begin(common::opposite(out_.stance), in.t_s, StanceSwitch::kEstimator);
        }
        if (out_.step_started) {
            r = &roles_.roles(out_.stance);
            out_.theta = r->theta_coeff.dot(in.q);
            out_.swing_corner_heights_m =
                swingCornerHeights(model_, in.q, r->swing_foot_link, r->stance_foot_link, sole_);
        }
    }
    out_.time_in_step_s = in.t_s - step_start_s_;
    if (out_.steps > 0 && out_.time_in_step_s < params_.impact_duration_s) out_.step_started = true;
    return out_;
}

}  // namespace stride::hzd
