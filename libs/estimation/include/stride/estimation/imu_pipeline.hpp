// The per-sample IMU pipeline of the state estimator (fused-angle paper §IV), and the three IMU
// calibrations run on it:
//
//   raw gyro -> gyro scale s(T) (GyroScaleModel: saturated linear interpolation in the IMU
//   temperature) -> IMU -> trunk mounting offset (ImuMountingOffset) -> gyro bias
//   auto-calibration (GyroBiasAutoCalibrator: rest detection; its bias replaces the estimator's
//   once apply_after_averaged_s of rest was averaged) -> attitude estimator (AttitudeEstimator),
//   whose accelerometer reading has the IMU's kinematic linear acceleration removed when the
//   caller says the support foot is fixed (KinematicAcceleration: its reference is updated from
//   the leg kinematics by the caller, kinematicAcceleration()).
//   The plain complementary filter (the accuracy baseline) runs on the same samples, without the
//   acceleration compensation.
//
// Calibrations (startCalibration): gyro scale at a low / high temperature (GyroScaleCalibrator on
// the estimator's fused yaw while the robot is turned through a known angle), IMU orientation
// offset (ImuOffsetCalibrator on raw samples of a still robot standing upright; the filters'
// state is re-expressed in the new trunk frame, changeImuToTrunk) and gyro bias (the
// auto-calibration's estimate after duration_s, stored in the IMU frame and raw units). A finished
// calibration is reported once, in the step's output; on success calibration() holds the new
// values for the calibration file.
// Time comes only from the samples' time stamps (dt = difference of consecutive utime_us).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

#include "stride/common/params.hpp"
#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/complementary_filter.hpp"
#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/estimation/gyro_scale_calibration.hpp"
#include "stride/estimation/imu_calibration.hpp"
#include "stride/estimation/imu_offset_calibration.hpp"
#include "stride/estimation/kinematic_acceleration.hpp"

namespace stride::estimation {

/// Config section bias_calibration: the auto-calibration and when the estimator takes its bias.
struct GyroBiasSettings {
    bool enabled = true;
    double apply_after_averaged_s = 1.0;  ///< rest averaged before the estimator takes the bias
    GyroBiasAutoCalibrationParams detector;
    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "gyro bias auto-calibration from rest detection (§IV)");
        v.param("apply_after_averaged_s", apply_after_averaged_s, {0.0, 1e6}, "s",
                "rest averaged before the attitude estimator takes the calibrated bias");
        detector.describe(v);  // same section: the detector's own keys
    }
};

/// Config section acceleration_compensation.
struct AccelerationCompensationSettings {
    KinematicAccelerationParams filter;  ///< enabled, cutoff, clamp (imu_position_m: robot.yaml)
    bool only_while_walking = true;      ///< a robot held in the air has no fixed foot
    double gait_state_timeout_s = 0.2;   ///< GAIT_STATE older than this: not walking
    template <class V>
    void describe(V& v) {
        filter.describe(v);
        v.flag("only_while_walking", only_while_walking,
               "compensate only while GAIT_STATE reports walking (a fixed support foot)");
        v.param("gait_state_timeout_s", gait_state_timeout_s, {0.001, 10.0}, "s",
                "a walking GAIT_STATE older than this no longer counts");
    }
};

struct ImuPipelineParams {
    AttitudeEstimatorParams attitude;
    ComplementaryFilterParams baseline;
    GyroBiasSettings bias_calibration;
    AccelerationCompensationSettings acceleration_compensation;
    template <class V>
    void describe(V& v) {
        v.section("attitude", attitude);
        v.section("baseline", baseline);
        v.section("bias_calibration", bias_calibration);
        v.section("acceleration_compensation", acceleration_compensation);
    }
};

/// One IMU sample as measured (IMU frame, raw units).
struct ImuSample {
    int64_t utime_us = 0;
    Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  ///< specific force
    double temperature_c = 0.0;
};

/// Values equal calib_cmd_t's kinds on the wire.
enum class ImuCalibrationKind : int8_t {
    kNone = 0,
    kGyroScaleLow = 1,
    kGyroScaleHigh = 2,
    kOrientationOffset = 3,
    kGyroBias = 4,
};

/// A calibration that ended in this step.
struct ImuCalibrationEvent {
    ImuCalibrationKind kind = ImuCalibrationKind::kNone;
    bool ok = false;      ///< the result was taken over: calibration() holds it
    std::string message;  ///< one line: the result, or why it failed
};

class ImuPipeline {
  public:
    /// `calibration`: the stored calibration (or the nominal model); its bias, if any, starts the
    /// estimator and the auto-calibration. Throws std::invalid_argument for bad params.
    ImuPipeline(const ImuPipelineParams& params, const ImuCalibration& calibration);

    /// One sample; `compensate_acceleration`: the support foot is fixed, so the kinematic
    /// acceleration is removed from the estimator's accelerometer reading. Calibrations that ended
    /// with this sample are appended to `events`.
    void step(const ImuSample& sample, bool compensate_acceleration,
              std::vector<ImuCalibrationEvent>& events);

    /// Starts a calibration (restarting one of the same kind). `reference_angle_rad`: gyro scale
    /// only, the known total turn. Returns "" or why it was refused (bad duration or angle).
    std::string startCalibration(ImuCalibrationKind kind, double duration_s,
                                 double reference_angle_rad = 0.0);
    /// The calibration running (the last started that has not ended), kNone if none.
    ImuCalibrationKind runningCalibration() const { return running_; }

    /// The frame change: a new IMU -> trunk mounting offset. The estimators' orientations (world <-
    /// trunk) and biases (trunk frame) are re-expressed in the new trunk frame, so the estimated
    /// IMU orientation is unchanged and no filter restarts (quick learning stays where it was).
    void changeImuToTrunk(const Eigen::Quaterniond& imu_to_trunk);

    /// A bias in the pipeline's frame (trunk, scaled) as the IMU measures it: IMU frame, raw
    /// units, at the last sample's scale (what the simulator's truth reports).
    Eigen::Vector3d toImuRaw(const Eigen::Vector3d& trunk_bias_rad_s) const {
        return offset_.imuToTrunk().conjugate() * trunk_bias_rad_s / last_scale_;
    }

    const AttitudeEstimator& attitude() const { return attitude_; }
    const ComplementaryFilter& baseline() const { return baseline_; }
    KinematicAcceleration& kinematicAcceleration() { return kinematic_acc_; }
    const GyroBiasAutoCalibrator& biasCalibrator() const { return bias_cal_; }
    const ImuMountingOffset& mountingOffset() const { return offset_; }
    const ImuCalibration& calibration() const { return calib_; }
    /// Time stamp of the last sample, -1 before the first.
    int64_t lastSampleUtime() const { return last_utime_us_; }

  private:
    void stepCalibrations(double dt, const ImuSample& m, double s,
                          std::vector<ImuCalibrationEvent>& events);
    void finished(ImuCalibrationKind kind);

    ImuPipelineParams params_;
    ImuCalibration calib_;
    GyroScaleModel scale_model_;
    ImuMountingOffset offset_;
    AttitudeEstimator attitude_;
    ComplementaryFilter baseline_;
    GyroBiasAutoCalibrator bias_cal_;
    KinematicAcceleration kinematic_acc_;
    GyroScaleCalibrator scale_cal_;
    ImuOffsetCalibrator offset_cal_;
    ImuCalibrationKind running_ = ImuCalibrationKind::kNone;
    bool scale_low_ = true;  // the gyro scale calibration running is the low-temperature one
    double bias_calib_left_s_ = 0.0;
    int64_t last_utime_us_ = -1;
    double last_scale_ = 1.0;
};

}  // namespace stride::estimation
