// The joint, abstract and inverse pose spaces of the fused-angle paper (§III-B, eq. 4-6).
//
// Joint space: the joint angles. Abstract space: per leg the extension eta, the leg angles
// xi_L = (angle_x, angle_y, angle_z) of the limb centre line and the foot angles
// xi_F = (foot_angle_x, foot_angle_y); per arm the extension and the arm angles. Inverse space: the
// foot (sole) pose relative to the trunk frame. Abstract <-> joint is closed form; inverse <->
// joint goes through the analytic leg kinematics of stride::model::LegKinematics (the only place
// that needs link lengths).
//
// All angles in rad, positions in m, frames x forward, y left, z up. Joint signs follow the URDF
// (right-hand rule about +x roll, +y pitch, +z yaw; the knee bends positive, the elbow negative).
//
// Extension: the paper defines eta = 1 - cos(q_knee / 2) in [0, 1] (0 straight, 1 folded). Stride
// extends it oddly, eta = sign(q_knee) (1 - cos(q_knee / 2)), so that a slightly hyperextended knee
// (the kid robot's knee limit is -0.05 rad) maps to a small negative extension and every conversion
// is an exact bijection; |eta| > 1 is coerced to 1 (knee +-pi). Arms use the same with the elbow's
// bending direction: eta_arm = -sign(q_elbow) (1 - cos(q_elbow / 2)).
#pragma once

#include "stride/model/leg_kinematics.hpp"

#include <Eigen/Geometry>

namespace stride::gait {

enum class LimbSide { kLeft, kRight };

// ---- joint space ------------------------------------------------------------------------------

struct JointLegPose {
    double hip_yaw = 0.0;
    double hip_roll = 0.0;
    double hip_pitch = 0.0;
    double knee_pitch = 0.0;
    double ankle_pitch = 0.0;
    double ankle_roll = 0.0;

    /// Canonical leg order (stride::model::LegJoint).
    model::Vector6d toVector() const;
    static JointLegPose fromVector(const model::Vector6d& q);
};

struct JointArmPose {
    double shoulder_pitch = 0.0;
    double shoulder_roll = 0.0;
    double elbow_pitch = 0.0;
};

/// The 18 joints of the kid robot, toVector()/fromVector() in the project-wide joint order
/// (legs left, right; arms left, right; see stride::model::kidJointOrder()).
struct JointPose {
    JointLegPose left_leg, right_leg;
    JointArmPose left_arm, right_arm;

    Eigen::VectorXd toVector() const;
    /// Throws std::invalid_argument unless q has 18 entries.
    static JointPose fromVector(const Eigen::VectorXd& q);
};

// ---- abstract space ---------------------------------------------------------------------------

struct AbstractLegPose {
    double extension = 0.0;     ///< eta, eq. (4): 0 straight, 1 fully folded (see header note)
    double angle_x = 0.0;       ///< xi_Lx = hip roll, eq. (5)
    double angle_y = 0.0;       ///< xi_Ly = hip pitch + knee / 2, eq. (5)
    double angle_z = 0.0;       ///< xi_Lz = hip yaw, eq. (4)
    double foot_angle_x = 0.0;  ///< xi_Fx = xi_Lx + ankle roll, eq. (6)
    double foot_angle_y = 0.0;  ///< xi_Fy = xi_Ly + ankle pitch + knee / 2, eq. (6)
};

struct AbstractArmPose {
    double extension = 0.0;  ///< 1 - cos(elbow / 2), positive when the elbow bends (negatively)
    double angle_x = 0.0;    ///< shoulder roll
    double angle_y = 0.0;    ///< shoulder pitch + elbow / 2 (arm centre line pitch)
};

struct AbstractPose {
    AbstractLegPose left_leg, right_leg;
    AbstractArmPose left_arm, right_arm;
};

// ---- inverse space ----------------------------------------------------------------------------

/// Foot sole pose in the trunk frame (the sole point of LegKinematicsParams::sole_in_foot_m,
/// 0.039 m below the ankle on the kid robot).
struct InverseLegPose {
    Eigen::Vector3d foot_pos = Eigen::Vector3d::Zero();            ///< m, trunk frame
    Eigen::Quaterniond foot_rot = Eigen::Quaterniond::Identity();  ///< foot relative to trunk

    Eigen::Isometry3d toIsometry() const;
    static InverseLegPose fromIsometry(const Eigen::Isometry3d& T);
    /// Sole position relative to the leg's hip point (trunk axes), e.g. for gait offsets.
    Eigen::Vector3d footPosFromHip(const model::LegKinematics& leg) const;
};

// ---- conversions ------------------------------------------------------------------------------

/// joint -> abstract, eq. (4)-(6).
AbstractLegPose toAbstract(const JointLegPose& joint);
/// abstract -> joint, eq. (4)-(6) solved for the joint angles (extension coerced to [-1, 1]).
JointLegPose toJoint(const AbstractLegPose& abstract);
AbstractArmPose toAbstract(const JointArmPose& joint);
JointArmPose toJoint(const AbstractArmPose& abstract);
AbstractPose toAbstract(const JointPose& joint);
JointPose toJoint(const AbstractPose& abstract);

/// joint -> inverse: leg forward kinematics.
InverseLegPose toInverse(const JointLegPose& joint, const model::LegKinematics& leg);
/// inverse -> joint: analytic leg IK; `ik` (optional) receives reachability and limit flags.
JointLegPose toJoint(const InverseLegPose& inverse, const model::LegKinematics& leg,
                     model::LegIkResult* ik = nullptr);
/// abstract -> inverse and back, through the joint space.
InverseLegPose toInverse(const AbstractLegPose& abstract, const model::LegKinematics& leg);
AbstractLegPose toAbstract(const InverseLegPose& inverse, const model::LegKinematics& leg,
                           model::LegIkResult* ik = nullptr);

// ---- left/right mirroring (reflection in the trunk's x-z plane) -------------------------------

JointLegPose mirrored(const JointLegPose& p);
JointArmPose mirrored(const JointArmPose& p);
AbstractLegPose mirrored(const AbstractLegPose& p);
AbstractArmPose mirrored(const AbstractArmPose& p);
/// Position y negated; rotation R -> S R S with S = diag(1, -1, 1), i.e. quaternion x and z
/// negated.
InverseLegPose mirrored(const InverseLegPose& p);
/// Swaps left and right limbs and mirrors each.
JointPose mirrored(const JointPose& p);
AbstractPose mirrored(const AbstractPose& p);

}  // namespace stride::gait
