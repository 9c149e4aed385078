#include "stride/planning/gait_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stride::planning {

namespace {

// Wraps into (−π, π] like the gait's phase.
double wrap(double mu) {
    double w = std::fmod(mu + std::numbers::pi, 2.0 * std::numbers::pi);
    if (w <= 0.0) w += 2.0 * std::numbers::pi;
    return w - std::numbers::pi;
}
}  // namespace

const char* toString(GaitCouplingStatus s) {
    switch (s) {
        case GaitCouplingStatus::kOk:
            return "ok";
        case GaitCouplingStatus::kFrequencyClamped:
            return "frequency_clamped";
        case GaitCouplingStatus::kPlanInvalid:
            return "plan_invalid";
        case GaitCouplingStatus::kSupportMismatch:
            return "support_mismatch";
    }
    return "unknown";
}

common::Side supportFootFromPhase(double mu_rad) {
    const double mu = wrap(mu_rad);
    // Right touches down at 0 and supports on [0, π); left from π (≡ −π) to 0.
    return (mu >= 0.0 && mu < std::numbers::pi) ? common::Side::kRight : common::Side::kLeft;
}

double phaseToTouchdown(double mu_rad) {
    const double mu = wrap(mu_rad);
    if (mu >= 0.0 && mu < std::numbers::pi)
        return std::numbers::pi - mu;  // right support: next touchdown at π
    return mu >= std::numbers::pi ? std::numbers::pi
                                  : -mu;  // left support: next at 0 (at π: a full step)
}

GaitCoupling coupleGait(const GaitCouplingParams& params, const PlannedStep& step, double mu_rad) {
    GaitCoupling out;
    if (!step.valid || !std::isfinite(step.time_to_touchdown_s) ||
        !std::isfinite(step.plan_age_s) || !step.landing_m.allFinite() || !std::isfinite(mu_rad)) {
        out.status = GaitCouplingStatus::kPlanInvalid;
        return out;
    }
    out.phase_to_touchdown_rad = phaseToTouchdown(mu_rad);
    if (supportFootFromPhase(mu_rad) != step.stance) {
        out.status = GaitCouplingStatus::kSupportMismatch;
        return out;
    }

    // Phase rate that reaches the next touchdown at the planned time (eq. 7 of the fused-angle
    // paper integrates mu at π f).
    const double remaining_s = step.time_to_touchdown_s - step.plan_age_s;
    double f = params.max_frequency_steps_s;
    if (remaining_s > params.min_time_to_touchdown_s)
        f = out.phase_to_touchdown_rad / std::numbers::pi / remaining_s;
    out.status = GaitCouplingStatus::kOk;
    if (f < params.min_frequency_steps_s || f > params.max_frequency_steps_s ||
        remaining_s <= params.min_time_to_touchdown_s) {
        out.status = GaitCouplingStatus::kFrequencyClamped;
        f = std::clamp(f, params.min_frequency_steps_s, params.max_frequency_steps_s);
    }
    out.frequency_steps_s = f;

    // Step sizes: left stance lands the right foot at −l_p + W, right stance the left at l_p + W.
    const double side = step.stance == common::Side::kLeft ? -1.0 : 1.0;
    out.sagittal_step_m = step.landing_m.x();
    out.lateral_step_m = step.landing_m.y() - side * params.pelvis_width_m;
    const double per_unit_x = out.sagittal_step_m >= 0.0 ? params.forward_step_per_unit_m
                                                         : params.backward_step_per_unit_m;
    const Eigen::Vector2d cmd(out.sagittal_step_m / per_unit_x,
                              out.lateral_step_m / params.sideways_step_per_unit_m);
    out.gait_command = cmd.cwiseMax(-1.0).cwiseMin(1.0);
    out.command_saturated = (out.gait_command - cmd).cwiseAbs().maxCoeff() > 0.0;
    return out;
}

Eigen::Vector2d stepOffsetCommand(const GaitCouplingParams& params,
                                  const Eigen::Vector2d& landing_m,
                                  const Eigen::Vector2d& nominal_landing_m,
                                  const Eigen::Vector2d& max_offset) {
    if (!landing_m.allFinite() || !nominal_landing_m.allFinite() || !(max_offset.minCoeff() >= 0.0))
        return Eigen::Vector2d::Zero();
    const double per_unit_x =
        landing_m.x() >= 0.0 ? params.forward_step_per_unit_m : params.backward_step_per_unit_m;
    const Eigen::Vector2d d = landing_m - nominal_landing_m;
    const Eigen::Vector2d cmd(d.x() / per_unit_x, d.y() / params.sideways_step_per_unit_m);
    return cmd.cwiseMax(-max_offset).cwiseMin(max_offset);
}

}  // namespace stride::planning
