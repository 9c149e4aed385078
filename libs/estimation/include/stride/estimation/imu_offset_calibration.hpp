// Orientation offset calibration between the IMU and trunk frames (fused-angle paper §IV: "An
// orientation offset calibration compensates for any differences in orientation between the trunk
// link frame and the frame of the inertial sensors").
//
// With the robot standing still in a pose whose trunk orientation is known (upright by default),
// the mean accelerometer reading gives world z in IMU coordinates, z_imu = mean(a)/|mean(a)|, and
// the known pose gives world z in trunk coordinates, z_trunk = R_trunk^T e_z. The offset is the
// rotation R_off (v_trunk = R_off v_imu) with R_off z_imu = z_trunk.
// Only the two tilt components (offset pitch and roll) are observable this way: a rotation of the
// IMU about the vertical leaves gravity unchanged, so the yaw offset cannot be measured from one
// static pose (it would need a heading reference, or rotations about horizontal axes compared
// with kinematics). Of the one-parameter family of solutions, the result is the one with zero
// fused yaw, i.e. a pure tilt of the IMU relative to the trunk: exact for an IMU mounted without
// a yaw error, whatever the known pose. If the IMU does have a yaw offset, the result still maps
// gravity right (pitch and roll of the trunk come out right) but the yaw part stays uncorrected.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/estimation/timed_calibration.hpp"

namespace stride::estimation {

/// A fixed IMU -> trunk rotation applied to every sample (before the attitude estimator, so the
/// estimator estimates the trunk orientation directly).
class ImuMountingOffset {
  public:
    explicit ImuMountingOffset(
        const Eigen::Quaterniond& imu_to_trunk = Eigen::Quaterniond::Identity())
        : q_(imu_to_trunk.normalized()) {}
    const Eigen::Quaterniond& imuToTrunk() const { return q_; }
    /// A vector (angular velocity, specific force) from IMU to trunk coordinates.
    Eigen::Vector3d toTrunk(const Eigen::Vector3d& v_imu) const { return q_ * v_imu; }
    /// world <- trunk from world <- IMU.
    Eigen::Quaterniond trunkOrientation(const Eigen::Quaterniond& world_from_imu) const {
        return world_from_imu * q_.conjugate();
    }

  private:
    Eigen::Quaterniond q_;
};

struct ImuOffsetCalibrationParams {
    double gravity_m_s2 = 9.80665;
    double max_acc_norm_error_m_s2 = 1.0;  ///< | |mean a| - g | above this: not a static pose
    double max_acc_std_m_s2 = 0.2;         ///< per-axis std above this: the robot moved
    double max_mean_gyro_rad_s = 0.1;      ///< |mean gyro| above this: the robot turned
    double min_duration_s = 1.0;           ///< shortest averaging time accepted
    double max_offset_rad = 0.35;          ///< larger offsets are reported as invalid (20 deg)
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const ImuOffsetCalibrationParams& p);

struct ImuOffsetCalibrationResult {
    bool valid = false;
    std::string message;
    Eigen::Quaterniond imu_to_trunk = Eigen::Quaterniond::Identity();  ///< R_off
    double offset_pitch_rad = 0.0;  ///< fused pitch of R_off (IMU tilt about trunk y)
    double offset_roll_rad = 0.0;   ///< fused roll of R_off
    Eigen::Vector3d mean_acc_m_s2 = Eigen::Vector3d::Zero();
    double max_acc_std_m_s2 = 0.0;
    double mean_gyro_norm_rad_s = 0.0;
    double duration_s = 0.0;
    std::size_t samples = 0;
};

class ImuOffsetCalibrator {
  public:
    explicit ImuOffsetCalibrator(const ImuOffsetCalibrationParams& params = {});

    /// Starts averaging for `duration_s` (>= min_duration_s) with the robot still in a pose of
    /// known trunk orientation (world <- trunk; only its tilt matters).
    /// Throws std::invalid_argument for a bad duration or orientation.
    void start(double duration_s,
               const Eigen::Quaterniond& known_trunk_orientation = Eigen::Quaterniond::Identity());

    /// Raw IMU-frame samples. Returns the result once duration_s has elapsed; samples with bad dt
    /// or non-finite values are ignored.
    std::optional<ImuOffsetCalibrationResult> addSample(double dt_s,
                                                        const Eigen::Vector3d& gyro_rad_s,
                                                        const Eigen::Vector3d& acc_m_s2);
    /// Ends now and returns the result (invalid if not running or too short).
    ImuOffsetCalibrationResult finish();
    void cancel() { window_.cancel(); }
    bool active() const { return window_.active(); }

  private:
    ImuOffsetCalibrationParams params_;
    TimedWindow window_;
    Eigen::Quaterniond trunk_ = Eigen::Quaterniond::Identity();
    // Sums relative to the first sample, so the variance has no cancellation at |a| = 9.8.
    Eigen::Vector3d acc_ref_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d acc_sum_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d acc_sq_sum_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero();
    std::size_t n_ = 0;
};

}  // namespace stride::estimation
