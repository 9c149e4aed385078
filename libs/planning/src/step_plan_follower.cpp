#include "stride/planning/step_plan_follower.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::planning {

void validate(const StepPlanFollowerParams& p) {
    auto require = [](bool ok, const char* field, const char* what) {
        if (!ok)
            throw std::invalid_argument(std::string("StepPlanFollowerParams.") + field + ": " +
                                        what);
    };
    require(std::isfinite(p.nominal_frequency_steps_s) && p.nominal_frequency_steps_s > 0,
            "nominal_frequency_steps_s", "must be > 0");
    require(std::isfinite(p.max_offset) && p.max_offset >= 0, "max_offset", "must be >= 0");
    require(std::isfinite(p.max_offset_lateral) && p.max_offset_lateral >= 0, "max_offset_lateral",
            "must be >= 0");
    require(std::isfinite(p.max_offset_rate_per_s) && p.max_offset_rate_per_s > 0,
            "max_offset_rate_per_s", "must be > 0");
    require(std::isfinite(p.max_plan_age_s) && p.max_plan_age_s > 0, "max_plan_age_s",
            "must be > 0");
    require(p.coupling.min_frequency_steps_s > 0 &&
                p.coupling.max_frequency_steps_s >= p.coupling.min_frequency_steps_s,
            "coupling", "needs 0 < min_frequency_steps_s <= max_frequency_steps_s");
    require(p.coupling.forward_step_per_unit_m > 0 && p.coupling.backward_step_per_unit_m > 0 &&
                p.coupling.sideways_step_per_unit_m > 0,
            "coupling", "steps per unit command must be > 0");
}

StepPlanFollower::StepPlanFollower(const StepPlanFollowerParams& params) : params_(params) {
    validate(params_);
}

double StepPlanFollower::phaseRateDelta(double timing_feedback_delta_steps_s) const {
    const bool plan_times_steps = out_.following && params_.timing_enabled;
    const double feedback = plan_times_steps && params_.supersedes_timing_feedback
                                ? 0.0
                                : timing_feedback_delta_steps_s;
    return feedback + out_.frequency_delta_steps_s;
}

void StepPlanFollower::reset() {
    out_ = StepPlanFollowerOutput{};
}

const StepPlanFollowerOutput& StepPlanFollower::update(double dt_s, const StepPlanInput& plan,
                                                       double phase_rad, bool walking) {
    const double dt = std::isfinite(dt_s) && dt_s > 0 ? dt_s : 0.0;
    Eigen::Vector2d target = Eigen::Vector2d::Zero();
    out_.following = false;
    out_.frequency_delta_steps_s = 0.0;
    out_.status = GaitCouplingStatus::kPlanInvalid;
    if (walking && plan.step.valid && plan.step.plan_age_s <= params_.max_plan_age_s) {
        const GaitCoupling c = coupleGait(params_.coupling, plan.step, phase_rad);
        out_.status = c.status;
        if (c.status == GaitCouplingStatus::kOk ||
            c.status == GaitCouplingStatus::kFrequencyClamped) {
            out_.following = true;
            if (params_.timing_enabled)
                out_.frequency_delta_steps_s =
                    c.frequency_steps_s - params_.nominal_frequency_steps_s;
            if (params_.location_enabled)
                target =
                    stepOffsetCommand(params_.coupling, plan.step.landing_m, plan.nominal_landing_m,
                                      {params_.max_offset, params_.max_offset_lateral});
        }
    }
    // Slew towards the target (zero when not following: fade out).
    const double max_step = params_.max_offset_rate_per_s * dt;
    out_.step_offset += (target - out_.step_offset).cwiseMax(-max_step).cwiseMin(max_step);
    return out_;
}

}  // namespace stride::planning
