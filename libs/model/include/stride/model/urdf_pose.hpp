#pragma once
// A URDF pose (urdfdom) as an Eigen isometry: the one conversion that libs/model's RobotModel and
// the simulator's robot description both use, so the two read a URDF frame the same way.
// Header-only; the includer links urdfdom.

#include <urdf_model/pose.h>

#include <Eigen/Geometry>

namespace stride::model {

// The quaternion is normalised (urdfdom's rpy parse gives a unit one; a hand-written xyzw may
// not be); a zero quaternion gives the identity rotation.
inline Eigen::Isometry3d isometryFromUrdf(const urdf::Pose& pose) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    if (q.norm() > 0) t.linear() = q.normalized().toRotationMatrix();
    return t;
}

}  // namespace stride::model
