// Gait coupling: turns the step planner's current plan (STEP_PLAN) into the two quantities a
// phase-driven gait (the CPG of walking_control) consumes in place of its fixed step: the gait
// phase rate and the swing amplitudes. This is how the fused-angle paper drove its capture steps,
// with the step-timing paper's adapted timing and location as the source.
//
// API (pure function, no state, no allocation):
//
//   stride::planning::GaitCouplingParams params;   // clamps and the gait's command calibration
//   stride::planning::PlannedStep step;            // from STEP_PLAN:
//   step.valid               = plan.valid;
//   step.stance              = plan.support_foot == 0 ? Foot::kLeft : Foot::kRight;
//   step.time_to_touchdown_s = plan.time_to_touchdown_s;
//   step.plan_age_s          = (now_us - plan.utime) * 1e-6;     // the plan is 1–2 cycles old
//   step.landing_m           = {plan.landing_pos_m[0], plan.landing_pos_m[1]};
//   const auto c = stride::planning::coupleGait(params, step, gait_phase_rad);
//   if (c.status != GaitCouplingStatus::kPlanInvalid &&
//       c.status != GaitCouplingStatus::kSupportMismatch) {
//       frequency_steps_s = c.frequency_steps_s;               // phase rate: mu += pi f dt, eq.
//       (7) gait_command.x = c.gait_command.x();                  // sagittal swing amplitude
//       gait_command.y = c.gait_command.y();                  // lateral swing amplitude
//   }                                                          // else: keep the gait's own values
//
// Phase convention (libs/gait/include/stride/gait/feedback_types.hpp): mu in (−π, π], one step
// is π; the right foot touches down at mu = 0 and supports on [0, π), the left touches down at
// mu = π and supports on [−π, 0) (and at exactly π). The next touchdown is thus at the next
// multiple of π, and the phase rate that lands on it when the planner wants is
//     f = (Δμ / π) / (T − t),   Δμ ∈ (0, π] the phase left in this step,
// clamped to [min_frequency_steps_s, max_frequency_steps_s].
//
// Swing amplitudes: the landing point u = (u_x, u_y) is relative to the stance foot, stance-yaw
// frame. The sagittal step is L = u_x; the lateral step is the drift of the feet's midpoint,
// W = u_y ± l_p (+ for left stance, whose swing foot lands at −l_p + W), positive to the left,
// the same W as stage 1's W_nom = v_y T. The gait command equivalent divides them by the step a
// unit command produces (walking_control's command map: max_forward_m_s / f_nominal etc.),
// clamped to [−1, 1].
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "stride/planning/nominal_step.hpp"

namespace stride::planning {

struct GaitCouplingParams {
    double min_frequency_steps_s = 1.0;  ///< phase-rate clamp (a late touchdown: slow, not stop)
    double max_frequency_steps_s = 4.0;  ///< phase-rate clamp (an imminent touchdown)
    /// Below this remaining time (after subtracting the plan's age) the touchdown counts as now:
    /// the maximum rate is used (avoids the division by ~0).
    double min_time_to_touchdown_s = 1e-3;
    /// Lateral foot separation of the planner's nominal step (stage 1's l_p).
    double pelvis_width_m = 0.15;
    // Step produced by a unit gait command at the gait's nominal frequency (command calibration).
    double forward_step_per_unit_m = 0.10;    ///< max_forward_m_s / f_nominal
    double backward_step_per_unit_m = 0.075;  ///< max_backward_m_s / f_nominal
    double sideways_step_per_unit_m = 0.05;   ///< max_sideways_m_s / f_nominal
};

/// The STEP_PLAN fields the coupling needs.
struct PlannedStep {
    bool valid = false;
    common::Side stance = common::Side::kLeft;
    double time_to_touchdown_s = 0.0;  ///< T − t when the plan was made
    double plan_age_s = 0.0;           ///< now − plan time; subtracted from time_to_touchdown_s
    Eigen::Vector2d landing_m = Eigen::Vector2d::Zero();  ///< u_T − u0, stance frame
};

enum class GaitCouplingStatus : std::uint8_t {
    kOk,
    kFrequencyClamped,  ///< the plan's timing needed a rate outside the clamps (clamped)
    kPlanInvalid,       ///< plan not valid or not finite: outputs are not to be used
    /// The plan's stance foot is not the phase's support foot (the plan predates the touchdown
    /// the gait just made, or the planner is out of step): outputs are not to be used.
    kSupportMismatch,
};
const char* toString(GaitCouplingStatus s);

struct GaitCoupling {
    GaitCouplingStatus status = GaitCouplingStatus::kPlanInvalid;
    double frequency_steps_s = 0.0;       ///< gait phase rate in steps/s (phase rate / π)
    double phase_to_touchdown_rad = 0.0;  ///< Δμ ∈ (0, π]
    double sagittal_step_m = 0.0;         ///< L = u_x
    double lateral_step_m = 0.0;          ///< W = u_y ± l_p, positive to the left
    Eigen::Vector2d gait_command = Eigen::Vector2d::Zero();  ///< (sagittal, lateral) in [−1, 1]
    /// True when the step sizes needed a command beyond ±1 (clamped).
    bool command_saturated = false;
};

/// Support foot of the gait phase mu (convention above).
common::Side supportFootFromPhase(double mu_rad);
/// Phase left until the next touchdown, in (0, π].
double phaseToTouchdown(double mu_rad);

/// The coupling for a plan and the gait's current phase mu (convention above).
GaitCoupling coupleGait(const GaitCouplingParams& params, const PlannedStep& step, double mu_rad);

/// Step adjustment as a gait command offset (for a gait whose own command already walks the
/// nominal step): (landing - nominal landing) / step per unit command, each axis clamped to
/// [-max_offset, max_offset] (sagittal, lateral). Undisturbed, the plan is nominal and the offset
/// exactly zero, so a gait calibrated slightly differently from the planner's nominal step is not
/// dragged to it. Sagittal uses the forward or backward calibration by the sign of the planned
/// step.
Eigen::Vector2d stepOffsetCommand(const GaitCouplingParams& params,
                                  const Eigen::Vector2d& landing_m,
                                  const Eigen::Vector2d& nominal_landing_m,
                                  const Eigen::Vector2d& max_offset);

}  // namespace stride::planning
