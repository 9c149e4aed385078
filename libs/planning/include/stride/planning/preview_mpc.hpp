// Velocity-referenced walking MPC with footsteps as variables: the preview controller of Herdt,
// Diedam, Wieber, Padois, Kheddar, Diehl, "Online walking motion generation with automatic
// footstep placement" (Advanced Robotics 2010), the step-timing paper's reference [13] and the
// baseline of its Fig. 4 (scenario S7).
//
// Herdt's QP previews N = 16 samples of T = 0.1 s (1.6 s) with a fixed step timing, and chooses the
// CoM jerks and the footsteps that start within the horizon to minimise
//   α/2 Σ ||ẋ_{k+i} − ẋ_ref||²  +  β/2 Σ ||z_{k+i} − foot_{k+i}||²  +  γ/2 Σ ||x⃛_{k+i}||²
// subject to the ZMP z within the support foot and the footsteps within the kinematic bounds.
// The step-timing paper compares on "an LIPM with point contact" with "the same parameters for
// both approaches": with a point foot the ZMP polygon is the foot itself, z = foot at every
// instant, so the CoP-centering term β is zero and the jerks are no longer free — the CoM follows
// the LIPM with its CoP on the previewed footsteps. Eliminating them leaves the footsteps as the
// only variables; the prediction is the exact LIPM solution (not a sampled jerk model), so the
// MPC sees the same plant as the simulation. What remains of Herdt's cost is the velocity
// tracking over the 16 samples; a small weight on each step's deviation from the nominal step
// (0, ∓l_p) takes the place of the CoP-centering term (it keeps the QP strictly convex when a
// footstep starts at the end of the horizon and picks the nominal step among equally good
// ones). Bounds: the step-timing paper's Table I box (L, W) between consecutive footsteps,
// mirrored by the stance foot as in StepAdaptationQp; the step duration is fixed.
//
// Frames: everything in the current stance frame (origin at the stance foot, x along the
// heading; the bench walks at heading 0).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "stride/math/qp.hpp"
#include "stride/planning/lipm.hpp"
#include "stride/planning/nominal_step.hpp"

namespace stride::planning {

struct PreviewMpcParams {
    double sample_period_s = 0.1;  ///< Herdt's T (jrl-walkgen QP_T_ 0.1 s)
    int horizon_samples = 16;      ///< N: 16 x 0.1 s = 1.6 s
    /// α: velocity tracking at every sample, (m/s)^-2 (Herdt: 1).
    double weight_velocity = 1.0;
    /// Deviation of each previewed step from the nominal step, m^-2: small against α so that
    /// the velocity tracking decides (in-place stepping is the same to 1 mm from 1e-6 to 0.1).
    double weight_step = 1e-3;

    template <class V>
    void describe(V& v) {
        v.param("sample_period_s", sample_period_s, {0.01, 0.5}, "s", "preview sample period T");
        v.param("horizon_samples", horizon_samples, {1, 100}, "1", "preview samples N");
        v.param("weight_velocity", weight_velocity, {1e-6, 1e6}, "s^2/m^2", "alpha, velocity");
        v.param("weight_step", weight_step, {1e-9, 1e6}, "1/m^2", "step deviation from nominal");
    }
};

struct PreviewMpcInput {
    double time_in_step_s = 0.0;   ///< t since the current step's touchdown
    double step_duration_s = 0.5;  ///< the fixed T_step of every previewed step
    /// CoM position relative to the stance foot and CoM velocity (stance frame).
    LipmState com_local;
    common::Side stance = common::Side::kLeft;
    Eigen::Vector2d velocity_ref_m_s = Eigen::Vector2d::Zero();  ///< ẋ_ref (stance frame)
    double pelvis_width_m = 0.2;  ///< l_p: the nominal step is (v_ref T, ∓l_p + v_ref,y T)
};

struct PreviewMpcResult {
    math::QpStatus status = math::QpStatus::kOptimal;
    /// The footsteps starting within the horizon, stance frame; [0] is the current swing foot's
    /// landing (at the end of this step).
    std::vector<Eigen::Vector2d> footsteps_m;
    Eigen::Vector2d landing_local_m = Eigen::Vector2d::Zero();
    int num_variables = 0;     ///< 2 x footsteps
    int num_inequalities = 0;  ///< two-sided rows: x and y of each step
    int qp_iterations = 0;
    double objective = 0.0;
};

class PreviewMpc {
  public:
    PreviewMpc(const PreviewMpcParams& params, const StepLimits& limits, double omega);

    const PreviewMpcResult& solve(const PreviewMpcInput& input);
    void resetWarmStart() { warm_start_.clear(); }

    /// Predicted CoM velocity at preview sample i (1..N) of the last solve, stance frame.
    Eigen::Vector2d predictedVelocity(int i) const;
    const PreviewMpcParams& params() const { return params_; }
    const math::QpProblem& problem() const { return qp_; }  ///< last QP (for tests/benchmarks)

  private:
    PreviewMpcParams params_;
    StepLimits limits_;
    double omega_;
    // Velocity at sample i = free_v_.row(i) (per axis) + vel_gain_.row(i) · U (same for x and y).
    Eigen::MatrixXd vel_gain_;
    Eigen::MatrixXd free_v_;  ///< N x 2
    Eigen::VectorXd last_x_;
    math::QpProblem qp_;
    math::DenseQpSolver solver_;
    math::QpResult qp_result_;
    math::QpActiveSet warm_start_;
    PreviewMpcResult result_;
};

}  // namespace stride::planning
