// LQR-based tuning of the sagittal PD fused-angle feedback (fused-angle paper §VI, eq. 18-24):
// continuous-time algebraic Riccati equation, Bryson's rule weights, and the conversions between
// PD output feedback (u = -Kp y - Kd y') and state feedback (u = -K x) of a 2-state SISO model.
#pragma once

#include <Eigen/Dense>

#include "stride/math/state_space.hpp"

namespace stride::math {

struct CareSolution {
    Eigen::MatrixXd P;                   ///< stabilising solution, symmetric PSD
    Eigen::MatrixXd K;                   ///< optimal gain R^-1 B^T P, u = -K x
    Eigen::VectorXcd closed_loop_poles;  ///< eig(A - B K)
    double residual = 0.0;               ///< ||A^T P + P A - P B R^-1 B^T P + Q||_F / ||Q||_F
    int sign_iterations = 0;             ///< matrix sign function iterations used
    int newton_iterations = 0;           ///< Newton-Kleinman refinement steps used
};

/// Solves A^T P + P A - P B R^-1 B^T P + Q = 0 for the stabilising P (minimiser of the cost of
/// eq. (23), J = int x^T Q x + u^T R u dt). Method: matrix sign function of the Hamiltonian
/// [A -B R^-1 B^T; -Q -A^T] (with determinant scaling), then Newton-Kleinman refinement with exact
/// Lyapunov solves. Throws std::invalid_argument for bad dimensions, non-symmetric or indefinite
/// Q / R, and std::runtime_error if (A, B) is not stabilisable or (A, Q) has unobservable modes on
/// the imaginary axis (Hamiltonian eigenvalues on the imaginary axis).
CareSolution solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);

/// Solves A^T X + X A + Q = 0 (Kronecker form, fine for the small n used here). Throws
/// std::runtime_error if A has eigenvalues a_i + a_j = 0 (no unique solution).
Eigen::MatrixXd solveContinuousLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Bryson's rule: diag(1 / max_i^2). Throws std::invalid_argument if any maximum is <= 0 or not
/// finite.
Eigen::MatrixXd brysonWeights(const Eigen::VectorXd& max_values);

/// PD gains on the output y = d_theta and its derivative: u = -kp y - kd y'.
struct PdGains {
    double kp = 0.0;
    double kd = 0.0;
};

/// eq. (22): state-feedback gains equivalent to PD output feedback on a SISO model with D = 0:
/// K = (1 + Kd C B)^-1 (Kp C + Kd C A). Derivation: y' = C A x + C B u, so
/// u = -Kp C x - Kd (C A x + C B u). Throws std::invalid_argument if the model is not SISO with
/// D = 0, std::domain_error if 1 + Kd C B = 0 (algebraic loop without solution).
Eigen::RowVectorXd pdToStateFeedback(const StateSpace& model, const PdGains& pd);

/// eq. (24): PD gains realising the state feedback K on a 2-state SISO model with D = 0:
/// [Kp Kd] = K [C; C A - C B K]^-1 (the inverse of eq. (22), which rearranges to
/// K = Kp C + Kd (C A - C B K)). Throws std::invalid_argument for a non 2-state SISO model and
/// std::domain_error if [C; C A - C B K] is singular (K not realisable by PD feedback).
PdGains stateFeedbackToPd(const StateSpace& model, const Eigen::RowVectorXd& K);

/// Closed-loop matrix A - B K of u = -K x.
Eigen::MatrixXd closedLoopA(const StateSpace& model, const Eigen::MatrixXd& K);

/// The identified model of the igus Humanoid Open Platform, eq. (19)-(20): input u = corrective
/// action activation, output y = fused pitch deviation d_theta. Poles 236.3 rad/s and 16.77 rad/s.
StateSpace paperSagittalModel();

}  // namespace stride::math
