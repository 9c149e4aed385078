// StepPlanFollower: lets a phase-driven gait walk on the step planner's adapted steps (issue 6,
// step-timing paper stage 2 -> fused-angle paper's capture-step interface). Each control cycle it
// turns the newest STEP_PLAN into
//  - a phase-rate change: the rate that lands on the planned touchdown (coupleGait) minus the
//    gait's nominal rate, and
//  - a step offset in gait-command units: (landing - nominal landing) / step per unit command
//    (stepOffsetCommand), rate-limited so that the re-planned step after each touchdown (the plan
//    is relative to the new stance foot) does not jerk the legs.
// Undisturbed the plan is nominal: no offset, and the rate change only corrects the small drift
// between the planner's and the gait's step clocks. An invalid, stale or out-of-step plan (support
// mismatch) fades the offset out and leaves the gait's own timing.
#pragma once

#include <Eigen/Core>

#include "stride/planning/gait_coupling.hpp"

namespace stride::planning {

struct StepPlanFollowerParams {
    bool timing_enabled = true;              ///< planned touchdown time drives the phase rate
    bool location_enabled = true;            ///< planned landing point offsets the step size
    double nominal_frequency_steps_s = 2.0;  ///< the gait's own rate
    double max_offset = 0.6;                 ///< |sagittal step offset|, gait-command units
    /// |lateral step offset|, gait-command units. Its own bound: a unit lateral command is the
    /// gait's full sideways step (max_sideways_m_s / f: 45 mm on the kid), which it walks
    /// routinely, while 0.6 of it (27 mm) is less than the lateral DCM's undisturbed scatter
    /// about its limit cycle (~35 mm RMS at touchdown, issue 19).
    double max_offset_lateral = 0.6;
    double max_offset_rate_per_s = 4.0;  ///< slew rate of the step offset
    double max_plan_age_s = 0.05;        ///< older plans are not followed
    /// While the plan times the steps, the fused angle timing feedback (fused-angle paper eq.
    /// 15-17) is left out of the phase rate: two timing mechanisms on one rate overreact.
    bool supersedes_timing_feedback = true;
    GaitCouplingParams coupling;

    // Config section walking_control.step_plan (flat keys). nominal_frequency_steps_s and the
    // coupling's step-per-unit calibration are derived from the CPG and the command map by the
    // reader, not configured.
    template <class V>
    void describe(V& v) {
        v.flag("timing", timing_enabled, "planned touchdown time drives the phase rate");
        v.flag("location", location_enabled, "planned landing point offsets the step size");
        v.flag("supersedes_timing_feedback", supersedes_timing_feedback,
               "leave the fused angle timing feedback out while following");
        v.param("max_step_offset", max_offset, {0.0, 2.0}, "1",
                "|sagittal step offset|, gait-command units");
        v.param("max_step_offset_lateral", max_offset_lateral, {0.0, 2.0}, "1",
                "|lateral step offset|, gait-command units");
        v.param("max_step_offset_rate_per_s", max_offset_rate_per_s, {0.01, 100.0}, "1/s",
                "slew rate of the step offset");
        v.param("max_plan_age_s", max_plan_age_s, {0.001, 1.0}, "s", "older plans not followed");
        v.param("min_frequency_steps_s", coupling.min_frequency_steps_s, {0.1, 10.0}, "steps/s",
                "phase-rate clamp, low");
        v.param("max_frequency_steps_s", coupling.max_frequency_steps_s, {0.1, 10.0}, "steps/s",
                "phase-rate clamp, high");
    }
};

struct StepPlanInput {
    PlannedStep step;
    Eigen::Vector2d nominal_landing_m = Eigen::Vector2d::Zero();
};

struct StepPlanFollowerOutput {
    GaitCouplingStatus status = GaitCouplingStatus::kPlanInvalid;
    bool following = false;                                 ///< the plan drives the gait this cycle
    double frequency_delta_steps_s = 0.0;                   ///< add to the gait's phase rate
    Eigen::Vector2d step_offset = Eigen::Vector2d::Zero();  ///< (sagittal, lateral) v_g units
};

class StepPlanFollower {
  public:
    explicit StepPlanFollower(const StepPlanFollowerParams& params);
    /// One cycle: dt since the last, the plan (valid = false when there is none), the gait phase
    /// and whether the gait is walking (not starting or stopping).
    const StepPlanFollowerOutput& update(double dt_s, const StepPlanInput& plan, double phase_rad,
                                         bool walking);
    const StepPlanFollowerOutput& output() const { return out_; }
    /// The gait's phase-rate change (steps/s) of this cycle from the plan (output()) and the
    /// fused angle timing feedback's own change: their sum, or the plan's alone while it times
    /// the steps and supersedes_timing_feedback is set; the feedback's when the plan is not
    /// followed (stale, invalid, the other stance).
    double phaseRateDelta(double timing_feedback_delta_steps_s) const;
    void reset();

  private:
    StepPlanFollowerParams params_;
    StepPlanFollowerOutput out_;
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const StepPlanFollowerParams& p);

}  // namespace stride::planning
