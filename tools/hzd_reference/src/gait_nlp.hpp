// The reference gait as a nonlinear program (steering paper §3; the paper's own optimisation [14]
// is not given): direct optimisation of the Bézier coefficients α_1..α_M of every joint and the
// step duration T, with α_0 = E α_M (position periodicity, eq. 7) eliminated.
//   min  torque_weight/L ∫ΓᵀΓ dt + torso_weight Σ_k tilt_k²        (trapezoidal in s)
//   s.t. q̇(0) = E I(q(1)) q̇(1)                       (eq. 7, velocity)
//        swing sole at (L, −W, 0), roll = pitch = yaw = 0 at s = 1   (flat-foot impact)
//        at s_k: ZMP inside the sole with a margin, F_z ≥ r m g, friction cone, θ̇ ≥ θ̇_min,
//                swing corners above the clearance profile (4s(1−s))² h_c, feet apart, torso tilt
//                bounded
//        impact impulse upward and inside the friction cone, the old stance foot leaving.
// Derivatives by central finite differences of the same evaluation (GaitEvaluator), the Hessian by
// IPOPT's limited-memory quasi-Newton update: the problem is small (≈ 85 variables, ≈ 250
// constraints) and each evaluation costs a few Newton–Euler passes.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "gait_spec.hpp"
#include "stride/hzd/gait_evaluator.hpp"

namespace stride::hzd::tool {

struct GaitNlpResult {
    bool converged = false;  ///< feasible (constraint violation < 1e-6)
    bool optimal = false;    ///< IPOPT's optimality test met (tol or acceptable level)
    int status = 0;          ///< Ipopt::ApplicationReturnStatus
    Eigen::MatrixXd alpha;
    double duration_s = 0.0;
    double objective = 0.0;
    double max_violation = 0.0;
};

class GaitProblem {
  public:
    GaitProblem(const model::RobotModel& model, const BipedRoles& roles, int torso_link,
                const GaitSpec& spec);
    int numVariables() const { return n_ * spec_.degree + 1; }
    int numConstraints() const;
    void pack(const Eigen::MatrixXd& alpha, double T, Eigen::VectorXd& x) const;
    void unpack(const Eigen::VectorXd& x, Eigen::MatrixXd& alpha, double& T) const;
    /// Objective and constraint values g (bounds in bounds()).
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) const;
    void bounds(Eigen::VectorXd& x_lo, Eigen::VectorXd& x_hi, Eigen::VectorXd& g_lo,
                Eigen::VectorXd& g_hi) const;
    const GaitSpec& spec() const { return spec_; }
    /// What constraint row i is (for diagnostics).
    static std::string rowName(int i);
    const GaitEvaluator& evaluator() const { return eval_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    GaitSpec spec_;
    GaitEvaluator eval_;
    int n_;
};

GaitNlpResult solveGait(const GaitProblem& problem, const Eigen::MatrixXd& alpha0, double T0,
                        int print_level);

}  // namespace stride::hzd::tool
