#include "stride/estimation/imu_offset_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "stride/estimation/timed_calibration.hpp"
#include "stride/math/fused_angles.hpp"

namespace stride::estimation {

void validate(const ImuOffsetCalibrationParams& p) {
    const char* t = "ImuOffsetCalibrationParams";
    if (!(std::isfinite(p.gravity_m_s2) && p.gravity_m_s2 > 0.0))
        throwInvalidArgument(t, "gravity_m_s2", p.gravity_m_s2, "must be finite and > 0");
    if (!(p.max_acc_norm_error_m_s2 > 0.0))
        throwInvalidArgument(t, "max_acc_norm_error_m_s2", p.max_acc_norm_error_m_s2,
                             "must be > 0");
    if (!(p.max_acc_std_m_s2 > 0.0))
        throwInvalidArgument(t, "max_acc_std_m_s2", p.max_acc_std_m_s2, "must be > 0");
    if (!(p.max_mean_gyro_rad_s > 0.0))
        throwInvalidArgument(t, "max_mean_gyro_rad_s", p.max_mean_gyro_rad_s, "must be > 0");
    if (!(std::isfinite(p.min_duration_s) && p.min_duration_s >= 0.0))
        throwInvalidArgument(t, "min_duration_s", p.min_duration_s, "must be finite and >= 0");
    if (!(p.max_offset_rad > 0.0))
        throwInvalidArgument(t, "max_offset_rad", p.max_offset_rad, "must be > 0");
}

ImuOffsetCalibrator::ImuOffsetCalibrator(const ImuOffsetCalibrationParams& params)
    : params_(params) {
    validate(params_);
}

void ImuOffsetCalibrator::start(double duration_s,
                                const Eigen::Quaterniond& known_trunk_orientation) {
    if (!(std::isfinite(duration_s) && duration_s > 0.0 && duration_s >= params_.min_duration_s))
        throwInvalidArgument("ImuOffsetCalibrator::start", "duration_s", duration_s,
                             "must be finite and >= ImuOffsetCalibrationParams.min_duration_s");
    const double n = known_trunk_orientation.norm();
    if (!(std::isfinite(n) && n > 0.5))
        throwInvalidArgument("ImuOffsetCalibrator::start", "known_trunk_orientation norm", n,
                             "must be a unit quaternion");
    window_.start(duration_s);
    trunk_ = known_trunk_orientation.normalized();
    acc_ref_.setZero();
    acc_sum_.setZero();
    acc_sq_sum_.setZero();
    gyro_sum_.setZero();
    n_ = 0;
}

std::optional<ImuOffsetCalibrationResult> ImuOffsetCalibrator::addSample(
    double dt_s, const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& acc_m_s2) {
    if (!window_.active()) return std::nullopt;
    if (!std::isfinite(dt_s) || dt_s < 0.0 || !gyro_rad_s.allFinite() || !acc_m_s2.allFinite())
        return std::nullopt;
    if (n_ == 0) acc_ref_ = acc_m_s2;
    const Eigen::Vector3d d = acc_m_s2 - acc_ref_;
    acc_sum_ += d;
    acc_sq_sum_ += d.cwiseAbs2();
    gyro_sum_ += gyro_rad_s;
    ++n_;
    if (window_.advance(dt_s)) return finish();
    return std::nullopt;
}

ImuOffsetCalibrationResult ImuOffsetCalibrator::finish() {
    ImuOffsetCalibrationResult r;
    if (!window_.close()) {
        r.message = "IMU offset calibration: not running (call start first)";
        return r;
    }
    r.samples = n_;
    r.duration_s = window_.elapsedS();
    if (n_ < 2 || window_.elapsedS() + 1e-9 < params_.min_duration_s) {
        r.message =
            "IMU offset calibration: only " + std::to_string(window_.elapsedS()) +
            " s of samples, need min_duration_s = " + std::to_string(params_.min_duration_s);
        return r;
    }
    const double n = static_cast<double>(n_);
    const Eigen::Vector3d mean_d = acc_sum_ / n;
    r.mean_acc_m_s2 = acc_ref_ + mean_d;
    const Eigen::Vector3d var = (acc_sq_sum_ / n - mean_d.cwiseAbs2()).cwiseMax(0.0);
    r.max_acc_std_m_s2 = std::sqrt(var.maxCoeff());
    r.mean_gyro_norm_rad_s = (gyro_sum_ / n).norm();

    const double acc_norm = r.mean_acc_m_s2.norm();
    if (std::fabs(acc_norm - params_.gravity_m_s2) > params_.max_acc_norm_error_m_s2) {
        r.message = "IMU offset calibration: mean |acc| = " + std::to_string(acc_norm) +
                    " m/s^2 is not gravity; the robot must stand still";
        return r;
    }
    if (r.max_acc_std_m_s2 > params_.max_acc_std_m_s2) {
        r.message = "IMU offset calibration: acc std " + std::to_string(r.max_acc_std_m_s2) +
                    " m/s^2 > max_acc_std_m_s2; the robot moved, repeat standing still";
        return r;
    }
    if (r.mean_gyro_norm_rad_s > params_.max_mean_gyro_rad_s) {
        r.message = "IMU offset calibration: mean |gyro| " +
                    std::to_string(r.mean_gyro_norm_rad_s) +
                    " rad/s > max_mean_gyro_rad_s; the robot turned, repeat standing still";
        return r;
    }

    // All rotations with R_off z_imu = z_trunk: q(h) = (cos h + sin h (0, z_trunk)) * q_min, q_min
    // the shortest arc. Pick the one with zero fused yaw (z component 0): the IMU is assumed
    // mounted without a yaw offset, which gravity cannot see. cos h A + sin h B = 0.
    const Eigen::Vector3d z_imu = r.mean_acc_m_s2 / acc_norm;
    const Eigen::Vector3d z_trunk = trunk_.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Quaterniond q_min = Eigen::Quaterniond::FromTwoVectors(z_imu, z_trunk);
    const Eigen::Quaterniond u(0.0, z_trunk.x(), z_trunk.y(), z_trunk.z());
    const double a = q_min.z(), b = (u * q_min).z();
    Eigen::Quaterniond q_off = q_min;
    if (std::hypot(a, b) > 1e-12) {
        const double h = std::atan2(-a, b);
        q_off = Eigen::Quaterniond(std::cos(h), std::sin(h) * z_trunk.x(),
                                   std::sin(h) * z_trunk.y(), std::sin(h) * z_trunk.z()) *
                q_min;
    }
    r.imu_to_trunk = math::canonicalQuat(q_off.normalized());
    const math::FusedAngles f = math::fusedFromQuat(r.imu_to_trunk);
    r.offset_pitch_rad = f.fused_pitch;
    r.offset_roll_rad = f.fused_roll;
    const double angle = math::rotationAngleBetween(Eigen::Quaterniond::Identity(), r.imu_to_trunk);
    if (angle > params_.max_offset_rad) {
        r.message = "IMU offset calibration: offset " + std::to_string(angle) +
                    " rad > max_offset_rad; check the IMU mounting and the known pose";
        return r;
    }
    r.valid = true;
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "IMU->trunk offset pitch %.4f rad, roll %.4f rad (yaw not observable), %zu "
                  "samples over %.1f s",
                  r.offset_pitch_rad, r.offset_roll_rad, r.samples, r.duration_s);
    r.message = buf;
    return r;
}

}  // namespace stride::estimation
