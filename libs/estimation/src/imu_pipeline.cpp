#include "stride/estimation/imu_pipeline.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace stride::estimation {

namespace {

// The stored bias (IMU frame, raw units, measured at T) in the pipeline's frame and scale.
Eigen::Vector3d storedBias(const ImuCalibration& c, const GyroScaleModel& scale,
                           const ImuMountingOffset& offset) {
    return Eigen::Vector3d(
        offset.toTrunk(scale.scale(c.gyro_bias_temperature_c) * c.gyro_bias_rad_s));
}

}  // namespace

ImuPipeline::ImuPipeline(const ImuPipelineParams& params, const ImuCalibration& calibration)
    : params_(params),
      calib_(calibration),
      scale_model_(calib_.scale),
      offset_(calib_.imu_to_trunk),
      attitude_(params_.attitude),
      baseline_(params_.baseline),
      bias_cal_(params_.bias_calibration.detector),
      kinematic_acc_(params_.acceleration_compensation.filter) {
    validate(params_.baseline);
    if (!(params_.bias_calibration.apply_after_averaged_s >= 0.0))
        throw std::invalid_argument("GyroBiasSettings.apply_after_averaged_s must be >= 0");
    if (calib_.have_bias) {
        attitude_.reset(Eigen::Quaterniond::Identity(), storedBias(calib_, scale_model_, offset_));
        bias_cal_.reset(storedBias(calib_, scale_model_, offset_));
    }
}

std::string ImuPipeline::startCalibration(ImuCalibrationKind kind, double duration_s,
                                          double reference_angle_rad) {
    try {
        switch (kind) {
            case ImuCalibrationKind::kGyroScaleLow:
            case ImuCalibrationKind::kGyroScaleHigh:
                scale_cal_.start(std::abs(reference_angle_rad), duration_s);
                scale_low_ = kind == ImuCalibrationKind::kGyroScaleLow;
                break;
            case ImuCalibrationKind::kOrientationOffset:
                offset_cal_.start(duration_s);
                break;
            case ImuCalibrationKind::kGyroBias:
                if (!(std::isfinite(duration_s) && duration_s > 0.0))
                    return "gyro bias calibration: duration must be > 0";
                bias_cal_.forget();
                bias_calib_left_s_ = duration_s;
                break;
            case ImuCalibrationKind::kNone:
                return "no calibration kind";
        }
    } catch (const std::exception& e) {
        return e.what();
    }
    running_ = kind;
    return "";
}

void ImuPipeline::changeImuToTrunk(const Eigen::Quaterniond& imu_to_trunk) {
    const Eigen::Quaterniond old = offset_.imuToTrunk();
    const Eigen::Quaterniond rel = imu_to_trunk * old.conjugate();  // old -> new trunk coordinates
    attitude_.reset((attitude_.orientation() * rel.conjugate()).normalized(),
                    rel * attitude_.gyroBias(), false);
    baseline_.reset((baseline_.orientation() * rel.conjugate()).normalized(), baseline_.gyroBias());
    bias_cal_.reset(rel * bias_cal_.state().bias_rad_s);
    offset_ = ImuMountingOffset(imu_to_trunk);
}

void ImuPipeline::step(const ImuSample& m, bool compensate_acceleration,
                       std::vector<ImuCalibrationEvent>& events) {
    const double dt =
        last_utime_us_ < 0 ? 0.0 : 1e-6 * static_cast<double>(m.utime_us - last_utime_us_);
    last_utime_us_ = m.utime_us;
    const double s = scale_model_.scale(m.temperature_c);
    last_scale_ = s;
    const Eigen::Vector3d gyro = offset_.toTrunk(s * m.gyro_rad_s);
    const Eigen::Vector3d acc = offset_.toTrunk(m.accel_m_s2);
    if (params_.bias_calibration.enabled) {
        const auto& b = bias_cal_.update(dt, gyro, acc);
        if (b.resting && b.averaged_time_s >= params_.bias_calibration.apply_after_averaged_s)
            attitude_.setGyroBias(b.bias_rad_s);
    }
    kinematic_acc_.propagate(dt, gyro - attitude_.gyroBias());
    attitude_.update(dt, gyro, compensate_acceleration ? kinematic_acc_.compensate(acc) : acc);
    baseline_.update(dt, gyro, acc);
    stepCalibrations(dt, m, s, events);
}

void ImuPipeline::finished(ImuCalibrationKind kind) {
    const bool scale =
        kind == ImuCalibrationKind::kGyroScaleLow || kind == ImuCalibrationKind::kGyroScaleHigh;
    const bool running_scale = running_ == ImuCalibrationKind::kGyroScaleLow ||
                               running_ == ImuCalibrationKind::kGyroScaleHigh;
    if (running_ == kind || (scale && running_scale)) running_ = ImuCalibrationKind::kNone;
}

void ImuPipeline::stepCalibrations(double dt, const ImuSample& m, double s,
                                   std::vector<ImuCalibrationEvent>& events) {
    char note[200];
    if (scale_cal_.active()) {
        if (auto r = scale_cal_.addSample(dt, attitude_.orientation(), s, m.temperature_c)) {
            const bool low = scale_low_;
            ImuCalibrationEvent e;
            e.kind = low ? ImuCalibrationKind::kGyroScaleLow : ImuCalibrationKind::kGyroScaleHigh;
            finished(e.kind);
            if (!r->valid) {
                e.message = "gyro scale calibration failed: " + r->message;
            } else {
                auto p = calib_.scale;
                (low ? p.low_temperature_c : p.high_temperature_c) = r->temperature_c;
                (low ? p.low_scale : p.high_scale) = r->scale;
                try {
                    validate(p);
                    calib_.scale = p;
                    scale_model_ = GyroScaleModel(p);
                    std::snprintf(note, sizeof note,
                                  "gyro scale %s: %.6f at %.2f C (measured %.4f rad, reference "
                                  "%.4f rad)",
                                  low ? "low" : "high", r->scale, r->temperature_c,
                                  r->measured_angle_rad, r->reference_angle_rad);
                    e.ok = true;
                    e.message = note;
                } catch (const std::exception& ex) {
                    e.message = std::string("gyro scale result not used: ") + ex.what();
                }
            }
            events.push_back(std::move(e));
        }
    }
    if (offset_cal_.active()) {
        if (auto r = offset_cal_.addSample(dt, m.gyro_rad_s, m.accel_m_s2)) {
            ImuCalibrationEvent e;
            e.kind = ImuCalibrationKind::kOrientationOffset;
            finished(e.kind);
            if (!r->valid) {
                e.message = "orientation offset calibration failed: " + r->message;
            } else {
                changeImuToTrunk(r->imu_to_trunk);
                calib_.imu_to_trunk = r->imu_to_trunk;
                calib_.have_offset = true;
                std::snprintf(note, sizeof note,
                              "orientation offset: pitch %.5f rad, roll %.5f rad",
                              r->offset_pitch_rad, r->offset_roll_rad);
                e.ok = true;
                e.message = note;
            }
            events.push_back(std::move(e));
        }
    }
    if (bias_calib_left_s_ > 0 && dt > 0) {
        bias_calib_left_s_ -= dt;
        if (bias_calib_left_s_ <= 0) {
            ImuCalibrationEvent e;
            e.kind = ImuCalibrationKind::kGyroBias;
            finished(e.kind);
            const auto& b = bias_cal_.state();
            if (b.averaged_time_s <= 0) {
                e.message =
                    "gyro bias calibration failed: no rest detected; keep the robot still and "
                    "retry";
            } else {
                calib_.gyro_bias_rad_s = offset_.imuToTrunk().conjugate() * b.bias_rad_s / s;
                calib_.gyro_bias_temperature_c = m.temperature_c;
                calib_.have_bias = true;
                std::snprintf(note, sizeof note, "gyro bias from %.2f s of rest",
                              b.averaged_time_s);
                e.ok = true;
                e.message = note;
            }
            events.push_back(std::move(e));
        }
    }
}

}  // namespace stride::estimation
