// Stage 2 of the step-timing paper (§II-C): per-control-cycle QP over the landing point u_T,
// τ = e^{ω0 T} and the DCM offset b, eq. (11)–(14).
#pragma once

#include <Eigen/Core>

#include "stride/math/qp.hpp"
#include "stride/planning/nominal_step.hpp"

namespace stride::planning {

struct StepAdaptationParams {
    /// Feedback on the step duration. False: T is fixed to T_nom and only the landing point
    /// adapts (the paper's comparison case, Fig. 2a).
    bool timing_adaptation_enabled = true;
    /// Feedback on the landing point. False: u_T fixed to the nominal landing point.
    bool location_adaptation_enabled = true;
    // Weights α1..α5 of eq. (14) (squared deviations from the nominal values). The paper asks for
    // a very high weight on the DCM offset; location and timing are cheap to change. Units:
    // 1/m² for u and b, 1 for τ (dimensionless).
    double weight_step_x = 1.0;  ///< α1
    double weight_step_y = 1.0;  ///< α2
    double weight_tau = 5.0;     ///< α3
    // α4 = α5 = 1e4: with 1e3 (α_b/α_τ = 200) the in-place gait (τ_nom = 5.75) kept T long and
    // accepted 8 cm offset errors after lateral pushes, halving the recoverable push (S7); from
    // 1e4 up the S7 maxima no longer change.
    double weight_offset_x = 1e4;  ///< α4
    double weight_offset_y = 1e4;  ///< α5
    /// T ≥ t + this margin: the landing is never placed in the past (or at the present instant),
    /// unless the previous cycle already planned it earlier (see previous_step_duration_s).
    double min_time_to_touchdown_s = 0.005;
    /// |b − b_nom| (each axis) above this: the nominal DCM offset is reported as not met.
    double offset_tolerance_m = 1e-3;
};

struct StepAdaptationInput {
    double time_in_step_s = 0.0;  ///< t, time since the current step started (touchdown)
    /// ξ_mea − u0 in the stance frame (u0 = stance foot = CoP of the point-foot LIPM).
    Eigen::Vector2d dcm_local_m = Eigen::Vector2d::Zero();
    common::Side stance = common::Side::kLeft;
    NominalStep nominal;  ///< stage-1 values for this step
    /// T planned by the previous cycle of this step (< 0: none, first cycle). When it is less than
    /// one margin ahead, the earliest landing is that time instead of t + margin: otherwise each
    /// cycle would push an imminent touchdown one margin later and the step would never land
    /// (whenever the margin exceeds the control period).
    double previous_step_duration_s = -1.0;
};

struct StepAdaptationResult {
    math::QpStatus status = math::QpStatus::kOptimal;
    /// The QP failed (only on invalid input such as NaN DCM): the nominal step is returned,
    /// with its duration no earlier than t + margin.
    bool fallback_used = false;
    Eigen::Vector2d landing_local_m = Eigen::Vector2d::Zero();  ///< u_T − u0, stance frame
    double tau = 1.0;                                           ///< τ = e^{ω0 T}
    double step_duration_s = 0.0;      ///< T = ln(τ)/ω0, from the start of the step
    double time_to_touchdown_s = 0.0;  ///< T − t
    Eigen::Vector2d dcm_offset_m = Eigen::Vector2d::Zero();  ///< b = ξ_T − u_T
    /// b − b_nom. The offset is the QP's relaxation: the equality (13) always has a solution, and
    /// the weight α4/α5 makes b deviate only when no landing point and time within the bounds
    /// realise b_nom (then more than one step is needed to return to the nominal gait).
    Eigen::Vector2d offset_error_m = Eigen::Vector2d::Zero();
    bool nominal_offset_met = true;
    // Which bounds hold the solution: on the bound (within 1e-9) and binding (multiplier ≠ 0).
    // With fixed timing the τ bounds are the fixed value and never reported.
    bool length_at_bound = false;      ///< u_x at L_min or L_max
    bool width_at_min = false;         ///< |u_y| at W_min (towards the stance foot)
    bool width_at_max = false;         ///< |u_y| at W_max
    bool duration_at_min = false;      ///< T at T_min
    bool duration_at_max = false;      ///< T at T_max
    bool duration_at_elapsed = false;  ///< T at t + margin (step as early as possible)
    /// t + margin exceeded T_max (T_nom with fixed timing): the upper τ bound was lifted to
    /// land as soon as possible.
    bool duration_overdue = false;
    int qp_iterations = 0;
};

/// Builds and solves eq. (14) in the stance frame. Variables x = [u_x, u_y, τ, b_x, b_y]:
///   min Σ α_i (x_i − x_i,nom)²
///   s.t. u − (ξ_mea − u0) e^{−ω0 t} τ + b = 0            (eq. 13, u0 = 0 in the stance frame)
///        L_min ≤ u_x ≤ L_max, lateral bounds mirrored by stance, e^{ω0 max(T_min, t_e)} ≤ τ
///        ≤ e^{ω0 T_max}, t_e = t + margin (or the previous T when that is sooner and > t).
/// Keeps its QP and warm start between calls: no allocation after the first solve.
class StepAdaptationQp {
  public:
    StepAdaptationQp(const StepAdaptationParams& params, const StepLimits& limits, double omega);

    const StepAdaptationResult& solve(const StepAdaptationInput& input);
    /// Forget the previous active set (e.g. after a reset of the gait).
    void resetWarmStart() { warm_start_.clear(); }

    const StepAdaptationParams& params() const { return params_; }
    const StepLimits& limits() const { return limits_; }
    double omega() const { return omega_; }
    const math::QpProblem& problem() const { return qp_; }  ///< last QP (for tests/benchmarks)

  private:
    StepAdaptationParams params_;
    StepLimits limits_;
    double omega_;
    math::QpProblem qp_;
    math::DenseQpSolver solver_;
    math::QpResult qp_result_;
    math::QpActiveSet warm_start_;
    StepAdaptationResult result_;
};

}  // namespace stride::planning
