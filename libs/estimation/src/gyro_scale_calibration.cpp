#include "stride/estimation/gyro_scale_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "stride/estimation/timed_calibration.hpp"
#include "stride/math/fused_angles.hpp"

namespace stride::estimation {

void validate(const GyroScaleModelParams& p) {
    const char* t = "GyroScaleModelParams";
    if (!std::isfinite(p.low_temperature_c))
        throwInvalidArgument(t, "low_temperature_c", p.low_temperature_c, "must be finite");
    if (!(std::isfinite(p.high_temperature_c) && p.high_temperature_c > p.low_temperature_c))
        throwInvalidArgument(t, "high_temperature_c", p.high_temperature_c,
                             "must be finite and greater than low_temperature_c");
    if (!(std::isfinite(p.low_scale) && p.low_scale > 0.0))
        throwInvalidArgument(t, "low_scale", p.low_scale, "must be finite and > 0");
    if (!(std::isfinite(p.high_scale) && p.high_scale > 0.0))
        throwInvalidArgument(t, "high_scale", p.high_scale, "must be finite and > 0");
}

GyroScaleModel::GyroScaleModel(const GyroScaleModelParams& params) : params_(params) {
    validate(params_);
}

double GyroScaleModel::scale(double temperature_c) const {
    const GyroScaleModelParams& p = params_;
    if (!std::isfinite(temperature_c)) return 0.5 * (p.low_scale + p.high_scale);
    if (temperature_c <= p.low_temperature_c) return p.low_scale;
    if (temperature_c >= p.high_temperature_c) return p.high_scale;
    const double u =
        (temperature_c - p.low_temperature_c) / (p.high_temperature_c - p.low_temperature_c);
    return p.low_scale + u * (p.high_scale - p.low_scale);
}

void validate(const GyroScaleCalibrationParams& p) {
    const char* t = "GyroScaleCalibrationParams";
    if (!(std::isfinite(p.min_reference_angle_rad) && p.min_reference_angle_rad > 0.0))
        throwInvalidArgument(t, "min_reference_angle_rad", p.min_reference_angle_rad,
                             "must be finite and > 0");
    if (!(p.max_tilt_rad > 0.0 && p.max_tilt_rad < 1.5))
        throwInvalidArgument(t, "max_tilt_rad", p.max_tilt_rad, "must be in (0, 1.5)");
    if (!(std::isfinite(p.min_scale) && p.min_scale > 0.0))
        throwInvalidArgument(t, "min_scale", p.min_scale, "must be finite and > 0");
    if (!(std::isfinite(p.max_scale) && p.max_scale > p.min_scale))
        throwInvalidArgument(t, "max_scale", p.max_scale, "must be finite and > min_scale");
}

GyroScaleCalibrator::GyroScaleCalibrator(const GyroScaleCalibrationParams& params)
    : params_(params) {
    validate(params_);
}

void GyroScaleCalibrator::start(double reference_angle_rad, double duration_s) {
    if (!(std::isfinite(reference_angle_rad) && reference_angle_rad > 0.0))
        throwInvalidArgument("GyroScaleCalibrator::start", "reference_angle_rad",
                             reference_angle_rad,
                             "must be finite and > 0 (total angle the robot is turned through)");
    if (!(std::isfinite(duration_s) && duration_s > 0.0))
        throwInvalidArgument("GyroScaleCalibrator::start", "duration_s", duration_s,
                             "must be finite and > 0");
    window_.start(duration_s);
    have_first_ = false;
    reference_angle_rad_ = reference_angle_rad;
    yaw_prev_ = yaw_unwrapped_ = yaw_extreme_ = 0.0;
    scale_sum_ = temperature_sum_ = 0.0;
    temperature_count_ = samples_ = tilted_samples_ = 0;
}

std::optional<GyroScaleCalibrationResult> GyroScaleCalibrator::addSample(
    double dt_s, const Eigen::Quaterniond& orientation, double applied_scale,
    double temperature_c) {
    if (!window_.active()) return std::nullopt;
    if (!std::isfinite(dt_s) || dt_s < 0.0 || !orientation.coeffs().allFinite() ||
        !(std::isfinite(applied_scale) && applied_scale > 0.0)) {
        return std::nullopt;
    }
    const math::TiltAngles t = math::tiltFromQuat(orientation.normalized());
    if (t.tilt_angle > params_.max_tilt_rad) ++tilted_samples_;
    if (!have_first_) {
        yaw_prev_ = t.fused_yaw;
        have_first_ = true;
    } else {
        // Unwrap: per-sample yaw steps are far below pi at any sensible rate.
        yaw_unwrapped_ += math::wrapAngle(t.fused_yaw - yaw_prev_);
        yaw_prev_ = t.fused_yaw;
        if (std::fabs(yaw_unwrapped_) > std::fabs(yaw_extreme_)) yaw_extreme_ = yaw_unwrapped_;
    }
    scale_sum_ += applied_scale;
    ++samples_;
    if (std::isfinite(temperature_c)) {
        temperature_sum_ += temperature_c;
        ++temperature_count_;
    }
    if (window_.advance(dt_s)) return finish();
    return std::nullopt;
}

GyroScaleCalibrationResult GyroScaleCalibrator::finish() {
    GyroScaleCalibrationResult r;
    if (!window_.close()) {
        r.message = "gyro scale calibration: not running (call start first)";
        return r;
    }
    r.reference_angle_rad = reference_angle_rad_;
    r.duration_s = window_.elapsedS();
    r.samples = samples_;
    r.temperature_c = temperature_count_ > 0
                          ? temperature_sum_ / static_cast<double>(temperature_count_)
                          : std::numeric_limits<double>::quiet_NaN();
    r.measured_angle_rad = std::fabs(yaw_extreme_) + std::fabs(yaw_extreme_ - yaw_unwrapped_);
    if (samples_ < 2) {
        r.message = "gyro scale calibration: no samples received";
        return r;
    }
    if (reference_angle_rad_ < params_.min_reference_angle_rad) {
        r.message = "gyro scale calibration: reference angle " +
                    std::to_string(reference_angle_rad_) +
                    " rad is below min_reference_angle_rad " +
                    std::to_string(params_.min_reference_angle_rad) +
                    "; turn the robot through a larger known angle";
        return r;
    }
    if (tilted_samples_ > 0) {
        r.message = "gyro scale calibration: " + std::to_string(tilted_samples_) +
                    " samples tilted more than max_tilt_rad; keep the robot upright while turning";
        return r;
    }
    if (!(r.measured_angle_rad > 0.0)) {
        r.message = "gyro scale calibration: the robot did not turn";
        return r;
    }
    const double mean_scale = scale_sum_ / static_cast<double>(samples_);
    r.correction = reference_angle_rad_ / r.measured_angle_rad;
    r.scale = mean_scale * r.correction;
    if (r.scale < params_.min_scale || r.scale > params_.max_scale) {
        r.message = "gyro scale calibration: scale " + std::to_string(r.scale) +
                    " outside [min_scale, max_scale] (measured " +
                    std::to_string(r.measured_angle_rad) + " rad vs reference " +
                    std::to_string(reference_angle_rad_) +
                    " rad); check the reference angle and that the robot was turned about the "
                    "vertical";
        return r;
    }
    r.valid = true;
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "gyro scale %.5f at %.1f C (measured %.4f rad, reference %.4f rad, %.1f s)",
                  r.scale, r.temperature_c, r.measured_angle_rad, r.reference_angle_rad,
                  r.duration_s);
    r.message = buf;
    return r;
}

}  // namespace stride::estimation
