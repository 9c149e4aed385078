// Linear time-invariant state-space models x' = A x + B u, y = C x + D u (continuous, eq. (18) of
// the fused-angle paper) or x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] (discrete, period
// dt_s > 0), with zero-order-hold conversion between the two and simulation.
#pragma once

#include <Eigen/Dense>

namespace stride::math {

struct StateSpace {
    Eigen::MatrixXd A, B, C, D;
    double dt_s = 0.0;  ///< 0: continuous time; > 0: discrete time with this sample period

    bool isDiscrete() const { return dt_s > 0.0; }
    Eigen::Index states() const { return A.rows(); }
    Eigen::Index inputs() const { return B.cols(); }
    Eigen::Index outputs() const { return C.rows(); }
    /// Throws std::invalid_argument naming the mismatching matrix if the dimensions disagree or an
    /// entry is not finite.
    void validate() const;
};

/// Convenience constructor for a continuous SISO model with D = 0 (the form of eq. (18)-(20)).
StateSpace makeSiso(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::RowVectorXd& C,
                    double D = 0.0);

/// Poles: eigenvalues of A (rad/s for continuous models, z-plane for discrete ones).
Eigen::VectorXcd poles(const StateSpace& sys);

/// Zero-order-hold discretisation with period dt_s > 0 (exact for piecewise constant inputs):
/// [Ad Bd; 0 I] = expm([A B; 0 0] dt).
StateSpace discretizeZoh(const StateSpace& continuous, double dt_s);

/// Inverse of discretizeZoh: A = logm(Ad)/dt, B = (int_0^dt e^(A s) ds)^-1 Bd, C, D unchanged.
/// Throws std::domain_error if Ad has an eigenvalue on the closed negative real axis (no real
/// continuous-time equivalent exists).
StateSpace continuousFromZoh(const StateSpace& discrete);

/// Steady-state gain -C A^-1 B + D (continuous) or C (I - A)^-1 B + D (discrete).
Eigen::MatrixXd dcGain(const StateSpace& sys);

/// SISO second-order transfer function G(s) = (b1 s + b0) / (s^2 + a1 s + a0) (+ d).
struct SecondOrderTf {
    double a1 = 0.0, a0 = 0.0, b1 = 0.0, b0 = 0.0, d = 0.0;
};
/// Transfer function of a 2-state SISO continuous model (realisation independent).
SecondOrderTf transferFunction2(const StateSpace& sys);
/// Observable canonical realisation A = [-a1 1; -a0 0], B = [b1; b0], C = [1 0]: state x1 = y.
StateSpace observableCanonical(const SecondOrderTf& tf);

/// Response of a discrete model to inputs u (one row per sample, one column per input) from state
/// x0 (zero if empty): y row k = C x[k] + D u[k]. Optionally returns the states (row k = x[k]).
Eigen::MatrixXd simulateDiscrete(const StateSpace& discrete, const Eigen::MatrixXd& u,
                                 const Eigen::VectorXd& x0 = Eigen::VectorXd(),
                                 Eigen::MatrixXd* states = nullptr);

}  // namespace stride::math
