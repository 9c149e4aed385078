// The stance-foot frame and the path parameter of a torque controller on the stance foot (the
// steering paper's ZMP controller, §2-4: its model is rooted at the stance foot, frame x0y0z0, and
// its reference is parametrised by theta), from the joint state and the attitude estimate only.
//
// Stance frame: origin at the stance sole point (sole_below_ankle_m below the ankle, on the sole),
// axes those of the stance foot link. Everything "in the stance frame" is pure kinematics
// (RobotModel rooted at the stance foot, which is taken as fixed): the trunk pose, its velocity
// J(q) qd and angular velocity.
// Odometry frame: world-aligned (z up, the attitude estimate's yaw), origin on the ground below the
// trunk origin at the first update. The stance foot's orientation in it is R_odom<-trunk (the
// estimate) times R_trunk<-stance (kinematics); its position is held while it is the stance foot
// and carried on at a support switch by the kinematic step from the old to the new sole (legged
// odometry), so it drifts only by the per-step kinematic errors.
// theta = q3 + q4 / 2 (steering paper eq. 8) with the paper's stance ankle pitch q3 and knee q4,
// which run from the stance foot: q3 = -ankle_pitch, q4 = -knee_pitch in URDF angles, so
// theta = -(ankle_pitch + knee_pitch / 2) of the stance leg, the pitch of the ankle -> hip line
// from the foot's vertical (exact when thigh = shin; config/robots/adult/robot.yaml).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

#include "stride/estimation/kinematic_state.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::estimation {

struct StanceFrameParams {
    std::string trunk_link = "trunk";
    std::string foot_link[2] = {"left_foot", "right_foot"};
    double sole_below_ankle_m = 0.039;  ///< robot.yaml robot.sole_below_ankle_m
    /// Joints of theta (eq. 8) per leg, [0] left, [1] right.
    std::string ankle_pitch_joint[2] = {"left_ankle_pitch", "right_ankle_pitch"};
    std::string knee_joint[2] = {"left_knee_pitch", "right_knee_pitch"};
};

struct StanceFrameInput {
    Eigen::VectorXd q;   ///< joint positions, model order
    Eigen::VectorXd qd;  ///< joint velocities, model order
    Eigen::Quaterniond odom_from_trunk = Eigen::Quaterniond::Identity();  ///< attitude estimate
    common::Side stance = common::Side::kLeft;  ///< support foot (KinematicState)
};

struct StanceFrameOutput {
    common::Side stance = common::Side::kLeft;
    Eigen::Vector3d stance_pos_odom_m = Eigen::Vector3d::Zero();
    Eigen::Quaterniond stance_quat_odom = Eigen::Quaterniond::Identity();  ///< odom <- stance
    Eigen::Vector3d base_pos_stance_m = Eigen::Vector3d::Zero();
    Eigen::Quaterniond base_quat_stance = Eigen::Quaterniond::Identity();  ///< stance <- trunk
    Eigen::Vector3d base_vel_stance_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d base_ang_vel_stance_rad_s = Eigen::Vector3d::Zero();
    double theta_rad = 0.0;
    double theta_rate_rad_s = 0.0;
    int support_switches = 0;
    bool valid = false;
};

class StanceFrame {
  public:
    /// `model` must outlive this object. Throws std::out_of_range for unknown links or joints and
    /// std::invalid_argument for a non-finite sole offset.
    StanceFrame(const model::RobotModel& model, StanceFrameParams params);

    /// Throws std::invalid_argument when q or qd do not have one entry per joint.
    const StanceFrameOutput& update(const StanceFrameInput& in);
    const StanceFrameOutput& output() const { return out_; }
    void reset();

  private:
    // Stance frame (sole point, foot axes) of foot f relative to the trunk.
    Eigen::Isometry3d soleInTrunk(const Eigen::VectorXd& q, int f) const;

    const model::RobotModel& model_;
    StanceFrameParams params_;
    int trunk_ = -1;
    int foot_[2] = {-1, -1};
    int ankle_[2] = {-1, -1};
    int knee_[2] = {-1, -1};
    StanceFrameOutput out_;
};

}  // namespace stride::estimation
