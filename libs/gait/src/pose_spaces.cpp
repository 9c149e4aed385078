#include "stride/gait/pose_spaces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::gait {
namespace {

double signOf(double x) {
    return x < 0.0 ? -1.0 : 1.0;
}

// eta = sign(k) (1 - cos(k / 2)), written as 2 sin^2(k / 4) so that small knee angles keep their
// relative precision (1 - cos loses all digits below ~1e-8 rad).
double extensionFromAngle(double k) {
    const double s = std::sin(0.25 * k);
    return signOf(k) * 2.0 * s * s;
}

// Inverse of extensionFromAngle: k = sign(eta) 2 acos(1 - |eta|) = sign(eta) 4 asin(sqrt(|eta|/2)).
double angleFromExtension(double eta) {
    const double a = std::min(std::abs(eta), 1.0);
    return signOf(eta) * 4.0 * std::asin(std::sqrt(0.5 * a));
}

}  // namespace

model::Vector6d JointLegPose::toVector() const {
    model::Vector6d q;
    q << hip_yaw, hip_roll, hip_pitch, knee_pitch, ankle_pitch, ankle_roll;
    return q;
}

JointLegPose JointLegPose::fromVector(const model::Vector6d& q) {
    return JointLegPose{q[0], q[1], q[2], q[3], q[4], q[5]};
}

Eigen::VectorXd JointPose::toVector() const {
    Eigen::VectorXd q(18);
    q.segment<6>(0) = left_leg.toVector();
    q.segment<6>(6) = right_leg.toVector();
    q.segment<3>(12) << left_arm.shoulder_pitch, left_arm.shoulder_roll, left_arm.elbow_pitch;
    q.segment<3>(15) << right_arm.shoulder_pitch, right_arm.shoulder_roll, right_arm.elbow_pitch;
    return q;
}

JointPose JointPose::fromVector(const Eigen::VectorXd& q) {
    if (q.size() != 18) {
        throw std::invalid_argument(
            "JointPose::fromVector: expected the 18 kid-robot joints, got " +
            std::to_string(q.size()));
    }
    JointPose p;
    p.left_leg = JointLegPose::fromVector(q.segment<6>(0));
    p.right_leg = JointLegPose::fromVector(q.segment<6>(6));
    p.left_arm = JointArmPose{q[12], q[13], q[14]};
    p.right_arm = JointArmPose{q[15], q[16], q[17]};
    return p;
}

Eigen::Isometry3d InverseLegPose::toIsometry() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = foot_rot.normalized().toRotationMatrix();
    T.translation() = foot_pos;
    return T;
}

InverseLegPose InverseLegPose::fromIsometry(const Eigen::Isometry3d& T) {
    return InverseLegPose{T.translation(), Eigen::Quaterniond(T.linear())};
}

Eigen::Vector3d InverseLegPose::footPosFromHip(const model::LegKinematics& leg) const {
    return foot_pos - leg.geometry().hip_point_m;
}

// ---- abstract <-> joint -----------------------------------------------------------------------

AbstractLegPose toAbstract(const JointLegPose& j) {
    AbstractLegPose a;
    const double half_knee = 0.5 * j.knee_pitch;
    a.extension = extensionFromAngle(j.knee_pitch);          // eq. (4)
    a.angle_z = j.hip_yaw;                                   // eq. (4)
    a.angle_y = j.hip_pitch + half_knee;                     // eq. (5)
    a.angle_x = j.hip_roll;                                  // eq. (5)
    a.foot_angle_y = a.angle_y + j.ankle_pitch + half_knee;  // eq. (6)
    a.foot_angle_x = a.angle_x + j.ankle_roll;               // eq. (6)
    return a;
}

JointLegPose toJoint(const AbstractLegPose& a) {
    JointLegPose j;
    j.knee_pitch = angleFromExtension(a.extension);
    const double half_knee = 0.5 * j.knee_pitch;
    j.hip_yaw = a.angle_z;
    j.hip_roll = a.angle_x;
    j.hip_pitch = a.angle_y - half_knee;
    j.ankle_pitch = a.foot_angle_y - a.angle_y - half_knee;
    j.ankle_roll = a.foot_angle_x - a.angle_x;
    return j;
}

AbstractArmPose toAbstract(const JointArmPose& j) {
    // The elbow bends negatively about +y: the extension is that of -elbow.
    return AbstractArmPose{extensionFromAngle(-j.elbow_pitch), j.shoulder_roll,
                           j.shoulder_pitch + 0.5 * j.elbow_pitch};
}

JointArmPose toJoint(const AbstractArmPose& a) {
    const double elbow = -angleFromExtension(a.extension);
    return JointArmPose{a.angle_y - 0.5 * elbow, a.angle_x, elbow};
}

AbstractPose toAbstract(const JointPose& j) {
    return AbstractPose{toAbstract(j.left_leg), toAbstract(j.right_leg), toAbstract(j.left_arm),
                        toAbstract(j.right_arm)};
}

JointPose toJoint(const AbstractPose& a) {
    return JointPose{toJoint(a.left_leg), toJoint(a.right_leg), toJoint(a.left_arm),
                     toJoint(a.right_arm)};
}

// ---- inverse <-> joint ------------------------------------------------------------------------

InverseLegPose toInverse(const JointLegPose& joint, const model::LegKinematics& leg) {
    return InverseLegPose::fromIsometry(leg.forward(joint.toVector()));
}

JointLegPose toJoint(const InverseLegPose& inverse, const model::LegKinematics& leg,
                     model::LegIkResult* ik) {
    const model::LegIkResult r = leg.inverse(inverse.toIsometry());
    if (ik) *ik = r;
    return JointLegPose::fromVector(r.q);
}

InverseLegPose toInverse(const AbstractLegPose& abstract, const model::LegKinematics& leg) {
    return toInverse(toJoint(abstract), leg);
}

AbstractLegPose toAbstract(const InverseLegPose& inverse, const model::LegKinematics& leg,
                           model::LegIkResult* ik) {
    return toAbstract(toJoint(inverse, leg, ik));
}

// ---- mirroring --------------------------------------------------------------------------------
// Reflection in the x-z plane keeps pitch angles and negates roll and yaw angles.

JointLegPose mirrored(const JointLegPose& p) {
    return JointLegPose{-p.hip_yaw,   -p.hip_roll,   p.hip_pitch,
                        p.knee_pitch, p.ankle_pitch, -p.ankle_roll};
}

JointArmPose mirrored(const JointArmPose& p) {
    return JointArmPose{p.shoulder_pitch, -p.shoulder_roll, p.elbow_pitch};
}

AbstractLegPose mirrored(const AbstractLegPose& p) {
    return AbstractLegPose{p.extension, -p.angle_x,      p.angle_y,
                           -p.angle_z,  -p.foot_angle_x, p.foot_angle_y};
}

AbstractArmPose mirrored(const AbstractArmPose& p) {
    return AbstractArmPose{p.extension, -p.angle_x, p.angle_y};
}

InverseLegPose mirrored(const InverseLegPose& p) {
    const Eigen::Quaterniond& q = p.foot_rot;
    return InverseLegPose{Eigen::Vector3d(p.foot_pos.x(), -p.foot_pos.y(), p.foot_pos.z()),
                          Eigen::Quaterniond(q.w(), -q.x(), q.y(), -q.z())};
}

JointPose mirrored(const JointPose& p) {
    return JointPose{mirrored(p.right_leg), mirrored(p.left_leg), mirrored(p.right_arm),
                     mirrored(p.left_arm)};
}

AbstractPose mirrored(const AbstractPose& p) {
    return AbstractPose{mirrored(p.right_leg), mirrored(p.left_leg), mirrored(p.right_arm),
                        mirrored(p.left_arm)};
}

}  // namespace stride::gait
