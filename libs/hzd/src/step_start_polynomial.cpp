#include "stride/hzd/step_start_polynomial.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::hzd {

void StepStartPolynomial::clear(int dim) {
    a_.setZero(dim);
    b_.setZero(dim);
    active_ = false;
}

void StepStartPolynomial::reset(const Eigen::VectorXd& y_i, const Eigen::VectorXd& y_rate_i,
                                double theta_i, double theta_rate_i, double theta_mid) {
    if (y_i.size() != y_rate_i.size()) {
        throw std::invalid_argument("StepStartPolynomial: y_i and y_rate_i differ in size");
    }
    const double span = theta_i - theta_mid;
    if (!(std::abs(span) > 1e-9) || !(std::abs(theta_rate_i) > 1e-9) || !std::isfinite(span) ||
        !std::isfinite(theta_rate_i)) {
        // No room before the middle of the step (or θ not moving): no correction rather than a
        // polynomial with huge coefficients.
        clear(static_cast<int>(y_i.size()));
        return;
    }
    theta_i_ = theta_i;
    theta_m_ = theta_mid;
    // p(s) = s³(a + b s): p(1) = a + b = y_i, dp/ds(1) = 3a + 4b = (ẏ_i/θ̇_i)(θ_i − θ_m).
    const Eigen::VectorXd slope_s = y_rate_i * (span / theta_rate_i);
    b_ = slope_s - 3.0 * y_i;
    a_ = y_i - b_;
    active_ = true;
}

void StepStartPolynomial::evaluate(double theta, Eigen::VectorXd& value, Eigen::VectorXd& d1,
                                   Eigen::VectorXd& d2) const {
    const Eigen::Index n = a_.size();
    value.setZero(n);
    d1.setZero(n);
    d2.setZero(n);
    if (!active_) return;
    const double span = theta_i_ - theta_m_;
    const double s = (theta - theta_m_) / span;
    if (s <= 0.0) return;  // past the middle of the step
    const double s2 = s * s, s3 = s2 * s;
    value = s3 * (a_ + s * b_);
    d1 = (3.0 * s2 * a_ + 4.0 * s3 * b_) / span;
    d2 = (6.0 * s * a_ + 12.0 * s2 * b_) / (span * span);
}

}  // namespace stride::hzd
