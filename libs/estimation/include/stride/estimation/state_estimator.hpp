// The state estimator: attitude (ImuPipeline, every IMU sample) and the kinematic state (CoM, DCM,
// support foot: KinematicState; stance-foot frame and theta: StanceFrame) from the joint state and
// the estimated orientation, once per step. The library object behind the state_estimator
// process: the process decodes IMU / JOINT_STATE / GAIT_STATE into an Input, calls step() at its
// loop rate and encodes the Output as EST_STATE (and EST_STATE_BASELINE).
//
// Determinism: IMU samples are processed in arrival order; joint states are applied by their time
// stamp, not by arrival: a step at now_us uses every joint state stamped before now_us (newest
// last) and keeps the later ones for the next step. servo_driver publishes the joint state of an
// instant in answer to the same clock tick as this step, and whether it arrives first is a race;
// by time stamp a live run and a replay of its log take the same inputs.
// Acceleration compensation (KinematicAcceleration) needs a fixed support foot: it is applied
// while a GAIT_STATE reporting walking is at most gait_state_timeout_s older than the IMU sample
// (only_while_walking), and its reference point is the lower sole of the last step (without the
// support hysteresis: a foot that has begun to lift is no fixed point; in double support either
// is).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

#include "stride/common/params.hpp"
#include "stride/estimation/imu_pipeline.hpp"
#include "stride/estimation/kinematic_state.hpp"
#include "stride/estimation/stance_frame.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/robot/robot_yaml.hpp"

namespace stride::estimation {

/// Config section stance_frame.
struct StanceFrameSettings {
    bool enabled = true;
    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled,
               "stance-foot frame, odometry and theta (steering paper eq. 8) in EST_STATE");
    }
};

/// Every tunable of the estimator, as the state_estimator config section lays them out.
struct StateEstimatorParams {
    ImuPipelineParams imu;  ///< attitude, baseline, bias_calibration, acceleration_compensation
    KinematicStateParams kinematics;
    StanceFrameSettings stance_frame;
    template <class V>
    void describe(V& v) {
        imu.describe(v);
        v.section("kinematics", kinematics);
        v.section("stance_frame", stance_frame);
    }
};

/// What the estimator knows of the robot (robot.yaml, URDF) beyond its config.
struct StateEstimatorRobot {
    Eigen::VectorXd halt_q;  ///< nominal pose, model order (z0 when kinematics.com_height_m <= 0)
    Eigen::Vector3d imu_position_m = Eigen::Vector3d::Zero();  ///< IMU origin, trunk frame
    double sole_below_ankle_m = KinematicStateParams{}.sole_below_ankle_m;  ///< robot.yaml robot.*
    std::string trunk_link = "trunk";
};

/// A robot's estimator geometry and nominal IMU mounting from its robot.yaml as
/// robot::loadRobotYaml reads it: imu.rpy_rad (IMU axes relative to the trunk, ZYX:
/// R = Rz Ry Rx), imu.position_m, robot.sole_below_ankle_m and robot.trunk_link. halt_q is left
/// to the caller.
struct StateEstimatorRobotFile {
    StateEstimatorRobot geometry;
    Eigen::Quaterniond nominal_imu_to_trunk = Eigen::Quaterniond::Identity();
};
StateEstimatorRobotFile stateEstimatorRobot(const robot::RobotYaml& robot);

/// A joint state as received: for each entry the model index of its joint (-1: not one of the
/// model's, ignored), position and velocity.
struct JointStateSample {
    int64_t utime_us = 0;
    std::vector<int> index;
    std::vector<double> position_rad;
    std::vector<double> velocity_rad_s;
};

struct GaitStateSample {
    int64_t utime_us = 0;
    bool walking = false;
};

/// Everything received since the previous step, in arrival order.
struct StateEstimatorInput {
    int64_t now_us = 0;
    std::vector<ImuSample> imu;
    std::vector<JointStateSample> joint_states;
    std::vector<GaitStateSample> gait_states;
};

struct StateEstimatorOutput {
    int64_t utime_us = 0;
    int64_t source_utime_us = 0;  ///< newest IMU sample used (0: none yet)
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world <- trunk
    math::FusedAngles fused;
    Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< trunk frame
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();         ///< IMU frame, raw units
    bool converged = false;                                            ///< quick learning done
    /// Kinematics: only once a joint state was applied (until then have_joints is false).
    bool have_joints = false;
    KinematicStateOutput kinematics;
    Eigen::VectorXd q;         ///< joint positions, model order
    Eigen::VectorXd qd;        ///< joint velocities, model order
    bool have_stance = false;  ///< stance_frame.enabled and have_joints
    StanceFrameOutput stance;
    double omega0_rad_s = 0.0;
    ImuCalibrationKind calibration_running = ImuCalibrationKind::kNone;
    /// The accuracy baseline (plain complementary filter) on the same samples.
    Eigen::Quaterniond baseline_orientation = Eigen::Quaterniond::Identity();
    math::FusedAngles baseline_fused;
    Eigen::Vector3d baseline_gyro_bias_rad_s = Eigen::Vector3d::Zero();  ///< IMU frame, raw
    /// Calibrations that ended in this step (on success, calibration() holds the new values).
    std::vector<ImuCalibrationEvent> calibration_events;
    int imu_samples = 0;          ///< samples processed in this step
    int compensated_samples = 0;  ///< of which with the acceleration compensation
};

class StateEstimator {
  public:
    /// `model` must outlive this object. Throws std::invalid_argument / std::out_of_range naming
    /// the problem (bad params, unknown link or joint, halt pose of the wrong size).
    StateEstimator(const model::RobotModel& model, const StateEstimatorParams& params,
                   const StateEstimatorRobot& robot, const ImuCalibration& calibration);

    const StateEstimatorOutput& step(const StateEstimatorInput& in);

    /// Starts an IMU calibration (ImuPipeline::startCalibration): "" or why it was refused.
    std::string startCalibration(ImuCalibrationKind kind, double duration_s,
                                 double reference_angle_rad = 0.0) {
        return imu_.startCalibration(kind, duration_s, reference_angle_rad);
    }
    const ImuCalibration& calibration() const { return imu_.calibration(); }
    const ImuPipeline& imu() const { return imu_; }
    const StateEstimatorOutput& output() const { return out_; }

  private:
    bool compensating(int64_t sample_utime_us) const;
    void applyJointStates(int64_t now_us);

    StateEstimatorParams params_;
    ImuPipeline imu_;
    KinematicState kinematics_;
    StanceFrame stance_frame_;
    int64_t gait_state_timeout_us_ = 0;
    int64_t walking_seen_utime_us_ = -1;  // newest GAIT_STATE reporting walking
    std::vector<JointStateSample> pending_joints_;
    int64_t last_step_us_ = -1;
    StateEstimatorOutput out_;
};

}  // namespace stride::estimation
