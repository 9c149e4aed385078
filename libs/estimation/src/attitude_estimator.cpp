#include "stride/estimation/attitude_estimator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::estimation {
namespace {

void require(bool ok, const char* field, double value, const char* what) {
    if (!ok) {
        throw std::invalid_argument(std::string("AttitudeEstimatorParams.") + field + " = " +
                                    std::to_string(value) + ": " + what);
    }
}

}  // namespace

void validate(const AttitudeEstimatorParams& p) {
    require(std::isfinite(p.kp_per_s) && p.kp_per_s >= 0.0, "kp_per_s", p.kp_per_s,
            "must be finite and >= 0");
    require(p.ti_s > 0.0, "ti_s", p.ti_s, "must be > 0 (inf disables bias learning)");
    require(std::isfinite(p.kp_quick_per_s) && p.kp_quick_per_s >= 0.0, "kp_quick_per_s",
            p.kp_quick_per_s, "must be finite and >= 0");
    require(p.ti_quick_s > 0.0, "ti_quick_s", p.ti_quick_s,
            "must be > 0 (inf disables bias learning)");
    require(std::isfinite(p.quick_learning_time_s) && p.quick_learning_time_s >= 0.0,
            "quick_learning_time_s", p.quick_learning_time_s, "must be finite and >= 0");
    require(std::isfinite(p.min_acc_norm_m_s2) && p.min_acc_norm_m_s2 >= 0.0, "min_acc_norm_m_s2",
            p.min_acc_norm_m_s2, "must be finite and >= 0");
    require(std::isfinite(p.acc_trust_band_m_s2) && p.acc_trust_band_m_s2 >= 0.0,
            "acc_trust_band_m_s2", p.acc_trust_band_m_s2, "must be finite and >= 0 (0: off)");
    require(std::isfinite(p.gravity_m_s2) && p.gravity_m_s2 > 0.0, "gravity_m_s2", p.gravity_m_s2,
            "must be finite and > 0");
    require(std::isfinite(p.max_dt_s) && p.max_dt_s > 0.0, "max_dt_s", p.max_dt_s,
            "must be finite and > 0");
}

AttitudeEstimator::AttitudeEstimator(const AttitudeEstimatorParams& params) : params_(params) {
    validate(params_);
    reset();
}

void AttitudeEstimator::setParams(const AttitudeEstimatorParams& params) {
    validate(params);
    params_ = params;
    if (params_.quick_learning_time_s <= 0.0) lambda_ = 1.0;
}

void AttitudeEstimator::reset(const Eigen::Quaterniond& orientation,
                              const Eigen::Vector3d& gyro_bias_rad_s, bool quick_learning) {
    q_hat_ = orientation.normalized();
    if (!q_hat_.coeffs().allFinite()) q_hat_ = Eigen::Quaterniond::Identity();
    bias_ = gyro_bias_rad_s.allFinite() ? gyro_bias_rad_s : Eigen::Vector3d::Zero();
    omega_.setZero();
    w_prev_.setZero();
    dq_prev_.setZero();
    has_history_ = false;
    lambda_ = (quick_learning && params_.quick_learning_time_s > 0.0) ? 0.0 : 1.0;
    kp_ = lambda_ * params_.kp_per_s + (1.0 - lambda_) * params_.kp_quick_per_s;
    ti_ = lambda_ * params_.ti_s + (1.0 - lambda_) * params_.ti_quick_s;
}

AttitudeUpdate AttitudeEstimator::update(double dt_s, const Eigen::Vector3d& gyro_rad_s,
                                         const Eigen::Vector3d& acc_m_s2) {
    if (!std::isfinite(dt_s) || dt_s <= 0.0) {
        ++counters_.skipped_bad_dt;
        return AttitudeUpdate::kSkipped;
    }
    if (!gyro_rad_s.allFinite()) {
        ++counters_.skipped_bad_gyro;
        return AttitudeUpdate::kSkipped;
    }
    double dt = dt_s;
    if (dt > params_.max_dt_s) {
        dt = params_.max_dt_s;
        ++counters_.clamped_dt;
    }

    // (1) Quick learning: blend from the quick to the nominal gains over T_QL.
    if (lambda_ < 1.0) {
        lambda_ = params_.quick_learning_time_s > 0.0
                      ? std::min(1.0, lambda_ + dt / params_.quick_learning_time_s)
                      : 1.0;
    }
    kp_ = lambda_ * params_.kp_per_s + (1.0 - lambda_) * params_.kp_quick_per_s;
    // Blend 1/Ti rather than Ti when one of them is infinite, so "no bias learning" stays finite.
    if (std::isinf(params_.ti_s) || std::isinf(params_.ti_quick_s)) {
        const double inv = lambda_ / params_.ti_s + (1.0 - lambda_) / params_.ti_quick_s;
        ti_ = inv > 0.0 ? 1.0 / inv : std::numeric_limits<double>::infinity();
    } else {
        ti_ = lambda_ * params_.ti_s + (1.0 - lambda_) * params_.ti_quick_s;
    }

    // (2)-(3) Measurement quaternion keeping the current fused yaw, and the correction rate.
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    const double acc_norm = acc_m_s2.norm();
    const bool acc_ok =
        std::isfinite(acc_norm) && acc_norm >= params_.min_acc_norm_m_s2 && acc_norm > 0.0;
    if (acc_ok) {
        const Eigen::Quaterniond q_y =
            math::quatFromYaw(math::fusedYawOfQuat(q_hat_)) * math::tiltQuatFromUpVector(acc_m_s2);
        const Eigen::Quaterniond q_err = q_hat_.conjugate() * q_y;
        // 2 w v = sin(error angle) * axis: same sign for q_err and -q_err.
        double trust = 1.0;
        if (params_.acc_trust_band_m_s2 > 0.0)
            trust = std::max(
                0.0, 1.0 - std::abs(acc_norm - params_.gravity_m_s2) / params_.acc_trust_band_m_s2);
        w = (2.0 * kp_ * trust * q_err.w()) * q_err.vec();
    } else {
        ++counters_.no_acc_correction;
    }
    if (!has_history_) w_prev_ = w;

    // (4) Bias: trapezoidal integration of bhat' = -(1/Ti) w.
    if (std::isfinite(ti_)) bias_ -= (dt / (2.0 * ti_)) * (w + w_prev_);

    // (5) Angular velocity with feedback, and trapezoidal integration of Qhat' = 1/2 Qhat (0,
    // omega).
    omega_ = gyro_rad_s - bias_;
    const Eigen::Vector3d omega_fb = omega_ + w;
    const Eigen::Quaterniond dq =
        q_hat_ *
        Eigen::Quaterniond(0.0, 0.5 * omega_fb.x(), 0.5 * omega_fb.y(), 0.5 * omega_fb.z());
    const Eigen::Vector4d dq_c = dq.coeffs();
    if (!has_history_) dq_prev_ = dq_c;
    q_hat_.coeffs() += (0.5 * dt) * (dq_c + dq_prev_);
    const double n2 = q_hat_.squaredNorm();
    if (n2 < 1e-24 || !std::isfinite(n2)) {
        q_hat_ = Eigen::Quaterniond::Identity();
        ++counters_.degenerate_resets;
    } else {
        q_hat_.coeffs() /= std::sqrt(n2);
    }

    w_prev_ = w;
    dq_prev_ = dq_c;
    has_history_ = true;
    ++counters_.updates;
    return acc_ok ? AttitudeUpdate::kFull : AttitudeUpdate::kGyroOnly;
}

}  // namespace stride::estimation
