#include "stride/estimation/complementary_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::estimation {

void validate(const ComplementaryFilterParams& p) {
    auto fail = [](const char* field, double v, const char* what) {
        throw std::invalid_argument(std::string("ComplementaryFilterParams.") + field + " = " +
                                    std::to_string(v) + ": " + what);
    };
    if (!(std::isfinite(p.time_constant_s) && p.time_constant_s >= 0.0))
        fail("time_constant_s", p.time_constant_s, "must be finite and >= 0");
    if (!(std::isfinite(p.min_acc_norm_m_s2) && p.min_acc_norm_m_s2 >= 0.0))
        fail("min_acc_norm_m_s2", p.min_acc_norm_m_s2, "must be finite and >= 0");
    if (!(std::isfinite(p.max_dt_s) && p.max_dt_s > 0.0))
        fail("max_dt_s", p.max_dt_s, "must be finite and > 0");
}

ComplementaryFilter::ComplementaryFilter(const ComplementaryFilterParams& params)
    : params_(params) {
    validate(params_);
}

void ComplementaryFilter::reset(const Eigen::Quaterniond& orientation,
                                const Eigen::Vector3d& gyro_bias_rad_s) {
    q_ = orientation.normalized();
    if (!q_.coeffs().allFinite()) q_ = Eigen::Quaterniond::Identity();
    bias_ = gyro_bias_rad_s.allFinite() ? gyro_bias_rad_s : Eigen::Vector3d::Zero();
}

bool ComplementaryFilter::update(double dt_s, const Eigen::Vector3d& gyro_rad_s,
                                 const Eigen::Vector3d& acc_m_s2) {
    if (!std::isfinite(dt_s) || dt_s <= 0.0 || !gyro_rad_s.allFinite()) {
        ++counters_.skipped;
        return false;
    }
    double dt = dt_s;
    if (dt > params_.max_dt_s) {
        dt = params_.max_dt_s;
        ++counters_.clamped_dt;
    }
    // Gyro prediction: exact rotation by (omega dt) over the step.
    const Eigen::Vector3d rot = (gyro_rad_s - bias_) * dt;
    const double angle = rot.norm();
    if (angle > 0.0) q_ = q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot / angle));

    const double acc_norm = acc_m_s2.norm();
    if (std::isfinite(acc_norm) && acc_norm > 0.0 && acc_norm >= params_.min_acc_norm_m_s2) {
        const Eigen::Quaterniond q_acc =
            math::quatFromYaw(math::fusedYawOfQuat(q_)) * math::tiltQuatFromUpVector(acc_m_s2);
        const double k = dt / (params_.time_constant_s + dt);  // 1 - alpha
        q_ = q_.slerp(k, q_acc);
    } else {
        ++counters_.no_acc_correction;
    }
    q_.normalize();
    ++counters_.updates;
    return true;
}

}  // namespace stride::estimation
