#include "stride/gait/feedback_limit_cycle.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::gait {

double ExpectedLimitCycle::expectedRoll(double mu) const {
    return p_.roll_offset_rad + p_.roll_magnitude_rad * std::sin(mu - p_.roll_phase_rad);
}

double ExpectedLimitCycle::expectedPitch(double mu) const {
    return p_.pitch_offset_rad + p_.pitch_magnitude_rad * std::sin(mu - p_.pitch_phase_rad);
}

FusedDeviation ExpectedLimitCycle::deviation(double fused_roll_rad, double fused_pitch_rad,
                                             double mu) const {
    return {fused_roll_rad - expectedRoll(mu), fused_pitch_rad - expectedPitch(mu)};
}

SineFit fitLimitCycle(const std::vector<double>& mu, const std::vector<double>& angle) {
    if (mu.size() != angle.size() || mu.size() < 3) {
        throw std::invalid_argument("fitLimitCycle: need >= 3 samples of equal length, got " +
                                    std::to_string(mu.size()) + " phases and " +
                                    std::to_string(angle.size()) + " angles");
    }
    // m sin(mu - p) = (m cos p) sin mu - (m sin p) cos mu: linear in [c, s_coef, c_coef].
    const Eigen::Index n = static_cast<Eigen::Index>(mu.size());
    Eigen::MatrixXd X(n, 3);
    Eigen::VectorXd y(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        X(k, 0) = 1.0;
        X(k, 1) = std::sin(mu[static_cast<std::size_t>(k)]);
        X(k, 2) = std::cos(mu[static_cast<std::size_t>(k)]);
        y(k) = angle[static_cast<std::size_t>(k)];
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    qr.setThreshold(1e-8);
    if (qr.rank() < 3) {
        throw std::runtime_error(
            "fitLimitCycle: the gait phases do not cover enough of the cycle; record whole steps");
    }
    const Eigen::Vector3d th = qr.solve(y);
    SineFit f;
    f.offset_rad = th(0);
    f.magnitude_rad = std::hypot(th(1), th(2));
    f.phase_rad = std::atan2(-th(2), th(1));
    f.rms_residual_rad = std::sqrt((X * th - y).squaredNorm() / static_cast<double>(n));
    return f;
}

}  // namespace stride::gait
