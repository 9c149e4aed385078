// Discrete-time LQR (steering paper §7.2, eq. 46–47: K by "DLQR" for the event-based yaw
// feedback): the stabilising solution of the discrete algebraic Riccati equation
//   P = Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A + Q,
// and the gain K = (R + Bᵀ P B)⁻¹ Bᵀ P A of u_k = −K x_k, which minimises Σ x_kᵀ Q x_k + u_kᵀ R
// u_k. Next to the continuous-time solveCare of lqr.hpp.
#pragma once

#include <Eigen/Dense>

namespace stride::math {

struct DareSolution {
    Eigen::MatrixXd P;                   ///< stabilising solution, symmetric PSD
    Eigen::MatrixXd K;                   ///< optimal gain, u = −K x
    Eigen::VectorXcd closed_loop_poles;  ///< eig(A − B K), all inside the unit circle
    double residual = 0.0;  ///< ‖Riccati right side − P‖_F / max(‖Q‖_F, ‖P‖_F)
    int doubling_iterations = 0;
};

/// Solves the DARE by the structure-preserving doubling algorithm (SDA): with G = B R⁻¹ Bᵀ,
///   A ← A (I + G H)⁻¹ A,  G ← G + A (I + G H)⁻¹ G Aᵀ,  H ← H + Aᵀ H (I + G H)⁻¹ A,
/// H starting at Q converges quadratically to P (H_k is the Riccati difference equation's P after
/// 2^k steps from P = Q, so it is the same solution the plain iteration reaches, only faster).
/// Throws std::invalid_argument for bad dimensions, NaN, non-symmetric or indefinite Q / R, and
/// std::runtime_error if the iteration does not converge or the result does not stabilise (A, B)
/// ((A, B) not stabilisable or (A, Q) with an unobservable mode on the unit circle).
DareSolution solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);

/// One step of the Riccati difference equation backwards in time (the finite-horizon recursion):
/// P ← Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A + Q.
Eigen::MatrixXd riccatiStep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P);

/// K = (R + Bᵀ P B)⁻¹ Bᵀ P A for a given P.
Eigen::MatrixXd dlqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

}  // namespace stride::math
