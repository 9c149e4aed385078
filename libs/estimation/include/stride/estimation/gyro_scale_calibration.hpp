// Gyro scale calibration at a low and a high temperature (fused-angle paper §IV): "High and low
// temperature gyro scale calibrations ensure through saturated linear interpolation that the
// angular velocities provided by the gyroscope are accurate in magnitude. The calibration is done
// by running the estimation while rotating the robot in an unbiased way through large known
// angles, and providing the appropriate calibration triggers."
//
// Pipeline: raw gyro -> GyroScaleModel (scale s(T)) -> [IMU -> trunk offset] -> attitude estimator
// (which removes the bias). The calibrator watches the estimator's fused yaw while the robot is
// turned about the vertical through a known total angle, and compares:
//   measured = |psi_ext - psi_0| + |psi_ext - psi_end|   (unwrapped fused yaw; psi_ext = the yaw
//              farthest from psi_0), reference = the known total angle.
// For a one-way turn this is |psi_end - psi_0|; for "N turns one way, then N turns back" it is the
// total, and a residual gyro bias b adds b (T_out - T_back), which cancels when both halves take
// equal time: that is the "unbiased way". Since the estimator integrated s_applied * raw, the true
// scale is s = s_applied * reference / measured.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/estimation/timed_calibration.hpp"

namespace stride::estimation {

struct GyroScaleModelParams {
    double low_temperature_c = 25.0;   ///< T_low of the low temperature calibration
    double low_scale = 1.0;            ///< s_low
    double high_temperature_c = 45.0;  ///< T_high of the high temperature calibration
    double high_scale = 1.0;           ///< s_high
};

/// Throws std::invalid_argument naming the field (temperatures finite with low < high, scales
/// finite and > 0).
void validate(const GyroScaleModelParams& p);

/// Saturated linear interpolation of the gyro scale in temperature.
class GyroScaleModel {
  public:
    explicit GyroScaleModel(const GyroScaleModelParams& params = {});
    const GyroScaleModelParams& params() const { return params_; }

    /// s_low for T <= T_low, s_high for T >= T_high, linear in between. A non-finite temperature
    /// (sensor without one, bad sample) gives the mean of s_low and s_high.
    double scale(double temperature_c) const;
    /// Scaled angular velocity s(T) * raw.
    Eigen::Vector3d apply(const Eigen::Vector3d& raw_gyro_rad_s, double temperature_c) const {
        return scale(temperature_c) * raw_gyro_rad_s;
    }

  private:
    GyroScaleModelParams params_;
};

struct GyroScaleCalibrationParams {
    double min_reference_angle_rad = 6.283185307179586;  ///< refuse turns smaller than one turn
    double max_tilt_rad = 0.5;  ///< fused yaw is only trusted below this tilt; more: invalid
    double min_scale = 0.7;     ///< results outside [min_scale, max_scale] are rejected
    double max_scale = 1.3;
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const GyroScaleCalibrationParams& p);

struct GyroScaleCalibrationResult {
    bool valid = false;
    std::string message;         ///< why it is invalid, or a one-line summary
    double scale = 1.0;          ///< new absolute scale s for temperature_c
    double correction = 1.0;     ///< reference / measured
    double temperature_c = 0.0;  ///< mean temperature during the calibration (NaN if none)
    double measured_angle_rad = 0.0;
    double reference_angle_rad = 0.0;
    double duration_s = 0.0;
    std::size_t samples = 0;
};

class GyroScaleCalibrator {
  public:
    explicit GyroScaleCalibrator(const GyroScaleCalibrationParams& params = {});

    /// Starts a calibration: the robot will be turned about the vertical through
    /// `reference_angle_rad` in total (> 0) within `duration_s` (> 0; the calibration ends by
    /// itself after that time). Restarts a calibration already running.
    /// Throws std::invalid_argument for a non-positive or non-finite argument.
    void start(double reference_angle_rad, double duration_s);

    /// Feeds the estimator output after each update. `applied_scale` is the scale the gyro samples
    /// were multiplied with (GyroScaleModel::scale). Returns the result once `duration_s` has
    /// elapsed (and the calibration stops); nullopt before, and when not active. Samples with a bad
    /// dt or non-finite values are ignored.
    std::optional<GyroScaleCalibrationResult> addSample(double dt_s,
                                                        const Eigen::Quaterniond& orientation,
                                                        double applied_scale, double temperature_c);

    /// Ends the calibration now (stop trigger) and returns its result; invalid if not active.
    GyroScaleCalibrationResult finish();
    void cancel() { window_.cancel(); }
    bool active() const { return window_.active(); }
    double elapsedTime() const { return window_.elapsedS(); }

  private:
    GyroScaleCalibrationParams params_;
    TimedWindow window_;
    bool have_first_ = false;
    double reference_angle_rad_ = 0.0;
    double yaw_prev_ = 0.0;       // wrapped fused yaw of the previous sample
    double yaw_unwrapped_ = 0.0;  // relative to the first sample
    double yaw_extreme_ = 0.0;    // unwrapped yaw farthest from the start
    double scale_sum_ = 0.0;
    double temperature_sum_ = 0.0;
    std::size_t temperature_count_ = 0;
    std::size_t samples_ = 0;
    std::size_t tilted_samples_ = 0;
};

}  // namespace stride::estimation
