#include "stride/estimation/kinematic_acceleration.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stride::estimation {

void validate(const KinematicAccelerationParams& p) {
    auto require = [](bool ok, const char* field, const char* what) {
        if (!ok)
            throw std::invalid_argument(std::string("KinematicAccelerationParams.") + field + ": " +
                                        what);
    };
    require(std::isfinite(p.cutoff_hz) && p.cutoff_hz > 0, "cutoff_hz", "must be > 0");
    require(std::isfinite(p.damping) && p.damping > 0, "damping", "must be > 0");
    require(std::isfinite(p.max_accel_m_s2) && p.max_accel_m_s2 >= 0, "max_accel_m_s2",
            "must be >= 0");
    require(std::isfinite(p.max_dt_s) && p.max_dt_s > 0, "max_dt_s", "must be > 0");
    require(p.imu_position_m.allFinite(), "imu_position_m", "must be finite");
}

KinematicAcceleration::KinematicAcceleration(const KinematicAccelerationParams& params)
    : params_(params) {
    validate(params_);
}

void KinematicAcceleration::reset() {
    have_state_ = false;
    support_foot_ = -1;
    for (auto& v : v_) v.setZero();
    accel_trunk_.setZero();
}

void KinematicAcceleration::propagate(double dt_s, const Eigen::Vector3d& trunk_rate_rad_s) {
    if (!(std::isfinite(dt_s) && dt_s > 0) || !trunk_rate_rad_s.allFinite()) return;
    const Eigen::Vector3d angle = trunk_rate_rad_s * dt_s;
    const double n = angle.norm();
    if (n < 1e-15) return;
    attitude_ = (attitude_ * Eigen::Quaterniond(Eigen::AngleAxisd(n, angle / n))).normalized();
}

const Eigen::Vector3d& KinematicAcceleration::update(double dt_s,
                                                     const Eigen::Vector3d (&sole_in_trunk_m)[2],
                                                     int support_foot) {
    if (support_foot != 0 && support_foot != 1)
        throw std::invalid_argument("KinematicAcceleration::update: support_foot must be 0 or 1");
    if (!params_.enabled) {
        reset();
        return accel_trunk_;
    }
    const Eigen::Matrix3d R = attitude_.toRotationMatrix();
    const Eigen::Vector3d p = R * (params_.imu_position_m - sole_in_trunk_m[support_foot]);
    if (!have_state_ || !(std::isfinite(dt_s) && dt_s > 0 && dt_s <= params_.max_dt_s) ||
        !p.allFinite()) {
        // (Re)start at rest on the current pose: no transient from a zero state.
        reset();
        x_[0] = x_[1] = p;
        have_state_ = p.allFinite();
        support_foot_ = support_foot;
        return accel_trunk_;
    }
    if (support_foot != support_foot_) {
        // p is now relative to the other sole: shift by the offset between the soles, both at
        // this instant (the trunk's motion since the last step does not enter the shift).
        const Eigen::Vector3d shift =
            R * (sole_in_trunk_m[support_foot_] - sole_in_trunk_m[support_foot]);
        x_[0] += shift;
        x_[1] += shift;
        support_foot_ = support_foot;
    }
    const double wc = 2.0 * std::numbers::pi * params_.cutoff_hz;
    Eigen::Vector3d input = p, a = Eigen::Vector3d::Zero();
    for (int k = 0; k < 2; ++k) {
        a = wc * wc * (input - x_[k]) - 2.0 * params_.damping * wc * v_[k];
        v_[k] += a * dt_s;  // semi-implicit Euler: stable for wc dt < 2
        x_[k] += v_[k] * dt_s;
        input = x_[k];
    }
    const double n = a.norm();
    if (n > params_.max_accel_m_s2) a *= params_.max_accel_m_s2 / n;
    accel_trunk_ = R.transpose() * a;
    return accel_trunk_;
}

}  // namespace stride::estimation
