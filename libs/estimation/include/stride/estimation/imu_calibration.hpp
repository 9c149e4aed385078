// The IMU calibration of one robot (fused-angle paper §IV): gyro scale model, IMU -> trunk mounting
// offset and gyro bias, as kept in the robot's calibration file (<robot>/calibration.yaml; written
// by state_estimator when a CALIB_CMD calibration succeeds, read at its start-up).
//
// File format (YAML; every key optional, absent: the nominal model):
//   gyro_scale: {low_temperature_c, low_scale, high_temperature_c, high_scale}   (GyroScaleModel)
//   imu_to_trunk_wxyz: [w, x, y, z]    v_trunk = q v_imu (normalised on reading)
//   gyro_bias_rad_s: [x, y, z]         IMU frame, raw gyro units (before the scale)
//   gyro_bias_temperature_c: T         IMU temperature when the bias was measured
//   info: {last: "..."}                free text for people (the last calibration done)
// Parsing and formatting only: the file is read and written by the process.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <string>

#include "stride/common/config.hpp"
#include "stride/estimation/gyro_scale_calibration.hpp"

namespace stride::estimation {

struct ImuCalibration {
    GyroScaleModelParams scale;
    Eigen::Quaterniond imu_to_trunk = Eigen::Quaterniond::Identity();  ///< v_trunk = q v_imu
    bool have_offset = false;  ///< false: imu_to_trunk is the robot's nominal mounting
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  ///< IMU frame, raw gyro units
    bool have_bias = false;
    /// IMU temperature when the bias was measured: the raw bias is turned into the pipeline's
    /// scaled rate with the scale at this temperature, s(T) (the inverse of how it was stored).
    /// NaN (files written before it was recorded): GyroScaleModel::scale(NaN), the mean of s_low
    /// and s_high, i.e. the scale halfway between the two calibration temperatures.
    double gyro_bias_temperature_c = std::numeric_limits<double>::quiet_NaN();
};

/// Reads a calibration file's contents. `nominal_imu_to_trunk` (robot.yaml imu.rpy_rad) is kept
/// when the file has no offset. Throws common::ConfigError naming the file and key for a value out
/// of range or an unknown key, std::invalid_argument for an inconsistent scale model.
ImuCalibration parseImuCalibration(const common::Config& file,
                                   const Eigen::Quaterniond& nominal_imu_to_trunk);

/// The file text that parseImuCalibration reads back exactly (every number with 17 significant
/// digits); `note` goes to info.last (quotes and backslashes escaped).
std::string formatImuCalibration(const ImuCalibration& c, const std::string& note);

/// The calibration file at `path` (parseImuCalibration), or the nominal IMU model (no bias, unit
/// scale, `nominal_imu_to_trunk`) when there is no such file; `from_file` says which.
struct LoadedImuCalibration {
    ImuCalibration calibration;
    bool from_file = false;
};
LoadedImuCalibration loadImuCalibrationFile(const std::string& path,
                                            const Eigen::Quaterniond& nominal_imu_to_trunk);

/// Writes formatImuCalibration(c, note) to `path` through a temporary file and a rename, so a
/// crash never leaves half a calibration. Throws std::runtime_error if it cannot be written.
void saveImuCalibrationFile(const std::string& path, const ImuCalibration& c,
                            const std::string& note);

}  // namespace stride::estimation
