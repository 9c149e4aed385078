// Modification of the tracked outputs at the start of each step, steering paper §4.4,
// eq. (26)–(29): a fourth-order polynomial in θ per output that starts at the output's error
// y_i and slope ẏ_i / θ̇_i just after the impact and joins zero (value, first and second
// derivative) at the middle of the step θ_m = (θ_i + θ_f)/2, past which it is identically zero.
//
// Eq. (27) is garbled in the text ("∂u_c/∂θ(θ_i) = ẏ_3i/θ_i"); since u̇_c = (∂u_c/∂θ) θ̇, the
// matching slope is ẏ_3i/θ̇_i, used here. The footnote's continuity of position, velocity and
// acceleration at θ_m gives the other three conditions: five in all for the five coefficients.
#pragma once

#include <Eigen/Core>

namespace stride::hzd {

/// u_c(θ) for a vector of outputs (any dimension). Written as u_c = s³ (a + b s) with
/// s = (θ − θ_m)/(θ_i − θ_m): the triple root at θ_m is the C² join, a + b and 3a + 4b give the
/// value and slope at θ_i.
class StepStartPolynomial {
  public:
    /// Zero correction until reset().
    StepStartPolynomial() = default;
    explicit StepStartPolynomial(int dim) { clear(dim); }

    /// New step: y_i = output error, y_rate_i = its time derivative, theta_rate_i = θ̇ just after
    /// the impact (must be non-zero), theta_i = θ now, theta_mid = θ_m (reference mid-step).
    void reset(const Eigen::VectorXd& y_i, const Eigen::VectorXd& y_rate_i, double theta_i,
               double theta_rate_i, double theta_mid);
    void clear(int dim);

    /// u_c, ∂u_c/∂θ, ∂²u_c/∂θ² at θ; all zero on the far side of θ_m (eq. 27, third line).
    void evaluate(double theta, Eigen::VectorXd& value, Eigen::VectorXd& d1,
                  Eigen::VectorXd& d2) const;
    bool active() const { return active_; }
    double thetaStart() const { return theta_i_; }
    double thetaMid() const { return theta_m_; }

  private:
    Eigen::VectorXd a_, b_;
    double theta_i_ = 0.0, theta_m_ = 1.0;
    bool active_ = false;
};

}  // namespace stride::hzd
