#pragma once
// 6-axis MEMS IMU error model (MPU-6000 class): gyro white noise, constant + random-walk bias,
// temperature-dependent gyro scale (linear between a low- and a high-temperature calibration
// point, saturated outside, as the fused-angle paper's §IV calibration assumes), accelerometer
// noise and bias, range saturation, and a small mounting misalignment between the IMU link of the
// URDF and the sensor axes. Deterministic for a given seed.

#include "stride/sim/rng.hpp"
#include "stride/sim/types.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>

namespace stride::sim {

struct ImuParams {
    // Sensor axes relative to the URDF imu link (roll, pitch, yaw; R = Rz * Ry * Rx).
    Eigen::Vector3d mount_offset_rpy_rad = Eigen::Vector3d(0.005, -0.01, 0.0);

    double gyro_noise_density_rad_s_sqrt_hz = 1.5e-4;  // per-sample std = density * sqrt(rate)
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d(0.01, -0.008, 0.005);  // initial bias
    double gyro_bias_random_walk_rad_s_sqrt_s = 2e-4;  // bias drift: std of the change over 1 s
    // Gyro scale: linear in temperature through (low, scale_low) and (high, scale_high),
    // saturated outside [low, high].
    double gyro_scale_temperature_low_c = 20.0;
    Eigen::Vector3d gyro_scale_low = Eigen::Vector3d(0.99, 0.99, 0.99);
    double gyro_scale_temperature_high_c = 50.0;
    Eigen::Vector3d gyro_scale_high = Eigen::Vector3d(1.01, 1.01, 1.01);
    double gyro_range_rad_s = 34.9;  // +-2000 deg/s

    double accel_noise_density_m_s2_sqrt_hz = 0.004;  // 400 ug/sqrt(Hz)
    Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d(0.05, -0.03, 0.08);
    double accel_range_m_s2 = 156.9;  // +-16 g

    // Die temperature: first-order approach from initial to final (time constant 0: constant).
    double temperature_initial_c = 35.0;
    double temperature_final_c = 35.0;
    double temperature_time_constant_s = 0.0;

    // No noise, no bias, unit scale, no misalignment: a perfect sensor.
    static ImuParams ideal();
    // Throws SimError naming the field when a value is out of range.
    void validate() const;
};

class ImuModel {
  public:
    ImuModel(const ImuParams& params, std::uint64_t seed);

    // Advances the error states (temperature, bias walk) by dt_s and returns one sample from the
    // true angular velocity and specific force, both expressed in the sensor frame.
    ImuReading sample(const Eigen::Vector3d& omega_sensor_rad_s,
                      const Eigen::Vector3d& specific_force_sensor_m_s2, double time_s,
                      double dt_s);

    // Rotation from the sensor frame to the URDF imu link frame.
    const Eigen::Quaterniond& mountOffset() const { return mount_offset_; }

    Eigen::Vector3d gyroBias() const { return gyro_bias_; }
    // Scale in force: the temperature model, or the override when one is set.
    Eigen::Vector3d gyroScale() const;
    double temperature() const { return temperature_; }
    static Eigen::Vector3d scaleAtTemperature(const ImuParams& p, double temperature_c);

    // Overrides for estimator tests (SIM_CONTROL IMU_ERRORS).
    void setGyroBias(const Eigen::Vector3d& bias_rad_s) { gyro_bias_ = bias_rad_s; }
    // Sets the temperature and holds it there (no further drift).
    void setTemperature(double temperature_c);
    // Fixed scale regardless of temperature; std::nullopt returns to the temperature model.
    void setGyroScaleOverride(const std::optional<Eigen::Vector3d>& scale) {
        scale_override_ = scale;
    }

    const ImuParams& params() const { return params_; }

  private:
    ImuParams params_;
    Rng rng_;
    Eigen::Quaterniond mount_offset_;
    Eigen::Vector3d gyro_bias_;
    double temperature_;
    double temperature_final_;
    std::optional<Eigen::Vector3d> scale_override_;
    std::int64_t seq_ = 0;
};

}  // namespace stride::sim
