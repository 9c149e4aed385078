// Rotation representations: quaternion, rotation matrix and ZYX Euler angles, and the conversions
// between them. Fused angles and tilt angles (Allgeuer & Behnke) are in fused_angles.hpp.
//
// Conventions (docs/CONTRIBUTING-helpers.md): x forward, y left, z up; a rotation maps body
// coordinates to world coordinates (v_world = R v_body, R = q.toRotationMatrix()); quaternions are
// (w, x, y, z) Eigen::Quaterniond and must be unit unless a function says otherwise.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stride::math {

/// Wraps an angle to (-pi, pi]. Exact (std::remainder); NaN stays NaN.
double wrapAngle(double angle_rad);

/// ZYX Euler angles: R = Rz(yaw) * Ry(pitch) * Rx(roll), yaw in (-pi, pi], pitch in [-pi/2, pi/2],
/// roll in (-pi, pi]. Gimbal lock at pitch = +-pi/2, where only yaw -+ roll is defined: the
/// conversions from a rotation then return the yaw that reproduces the rotation for the roll they
/// chose, so the round trip rotation -> Euler -> rotation stays exact.
struct EulerZYX {
    double yaw = 0.0;
    double pitch = 0.0;
    double roll = 0.0;
};

/// Rotation about the world z axis by `yaw_rad`.
Eigen::Quaterniond quatFromYaw(double yaw_rad);

Eigen::Matrix3d rotmatFromQuat(const Eigen::Quaterniond& q);
/// Any proper orthonormal matrix; the result has w >= 0.
Eigen::Quaterniond quatFromRotmat(const Eigen::Matrix3d& R);

Eigen::Quaterniond quatFromEuler(const EulerZYX& e);
Eigen::Matrix3d rotmatFromEuler(const EulerZYX& e);
EulerZYX eulerFromRotmat(const Eigen::Matrix3d& R);
EulerZYX eulerFromQuat(const Eigen::Quaterniond& q);

/// The representative of {q, -q} with w >= 0 (for comparisons and printing).
Eigen::Quaterniond canonicalQuat(const Eigen::Quaterniond& q);

/// Angle in [0, pi] of the rotation that takes a to b (q and -q are the same rotation). Accurate
/// for tiny angles too (uses atan2 of the vector and scalar parts, not acos).
double rotationAngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace stride::math
