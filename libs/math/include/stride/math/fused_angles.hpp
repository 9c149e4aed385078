// Fused angles and tilt angles (Allgeuer & Behnke, "Fused Angles: A Representation of Body
// Orientation for Balance", IROS 2015; used by the fused-angle paper §IV).
//
// Any orientation is split uniquely as q = qz(fused_yaw) * q_tilt, where q_tilt rotates by the tilt
// angle alpha about a horizontal axis at the tilt axis angle gamma from the x axis:
//   q = (cos(a/2) cos(psi/2), sin(a/2) cos(gamma + psi/2), sin(a/2) sin(gamma + psi/2),
//        cos(a/2) sin(psi/2)).
// Fused pitch and roll are the angles of the body x and y axes above the horizontal plane:
//   sin(theta) = -R20 = sin(alpha) sin(gamma),   sin(phi) = R21 = sin(alpha) cos(gamma),
// and hemi says whether the body z axis points into the upper hemisphere (R22 >= 0, alpha <= pi/2),
// which the pitch/roll pair cannot tell. Same frames and quaternion conventions as rotations.hpp.
//
// Singularities and accuracy:
//  - alpha = pi (upside down): fused yaw and gamma are undefined; the functions return a fused yaw
//    of 0 (when the input makes w = z = 0 exactly) and whatever gamma makes the rotation right.
//  - alpha = 0: gamma is undefined and returned as 0.
//  - Hemisphere boundary alpha = pi/2: cos(alpha) = +-sqrt(1 - sin^2 theta - sin^2 phi) has a
//  square
//    root singularity, so rounding errors of theta and phi (1e-16) grow to sqrt(1e-16) = 1e-8 in
//    the rotation for a generic gamma right at the boundary (less than 1e-9 when |cos alpha| >
//    1e-7). This is a property of the representation, not of the code; tilt angles have no such
//    loss.
//  Elsewhere every conversion is accurate to a few 1e-16 (atan2 forms instead of asin/acos).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/math/rotations.hpp"

namespace stride::math {

/// Fused angles (psi, theta, phi, h).
struct FusedAngles {
    double fused_yaw = 0.0;    ///< psi in (-pi, pi]
    double fused_pitch = 0.0;  ///< theta in [-pi/2, pi/2], positive: body x axis below horizontal
    double fused_roll = 0.0;   ///< phi in [-pi/2, pi/2], positive: body y axis above horizontal
    bool hemi = true;          ///< true: body z axis in the upper hemisphere (h = +1)
};

/// Tilt angles (psi, gamma, alpha).
struct TiltAngles {
    double fused_yaw = 0.0;        ///< psi in (-pi, pi]
    double tilt_axis_angle = 0.0;  ///< gamma in (-pi, pi]: direction of the tilt axis from world x
    double tilt_angle = 0.0;       ///< alpha in [0, pi]: how far body z is from world z
};

// --- Fused yaw -----------------------------------------------------------------------------------

/// psi = 2 atan2(z, w), wrapped.
double fusedYawOfQuat(const Eigen::Quaterniond& q);
/// Same from a rotation matrix, with the four trace branches so it is exact for every rotation.
double fusedYawOfRotmat(const Eigen::Matrix3d& R);

/// q_tilt = qz(-psi) * q: the yaw-free part (zero fused yaw, same tilt). Result has w >= 0.
Eigen::Quaterniond removeFusedYaw(const Eigen::Quaterniond& q);
Eigen::Matrix3d removeFusedYaw(const Eigen::Matrix3d& R);
/// qz(fused_yaw_rad) * removeFusedYaw(q): same tilt, fused yaw replaced.
Eigen::Quaterniond withFusedYaw(const Eigen::Quaterniond& q, double fused_yaw_rad);

// --- Tilt quaternions ----------------------------------------------------------------------------

/// Pure tilt (zero fused yaw): rotation by alpha about the horizontal axis (cos gamma, sin gamma,
/// 0).
Eigen::Quaterniond quatFromTilt(double tilt_axis_angle_rad, double tilt_angle_rad);

/// The pure tilt (zero fused yaw) of a body whose measured "up" direction is `up_in_body` (e.g. the
/// accelerometer reading at rest: world z in body coordinates; need not be unit, must be nonzero
/// and finite). Exactly upside down (up = -z) it tilts about the x axis (gamma = 0).
Eigen::Quaterniond tiltQuatFromUpVector(const Eigen::Vector3d& up_in_body);

// --- Fused angles --------------------------------------------------------------------------------

FusedAngles fusedFromQuat(const Eigen::Quaterniond& q);
FusedAngles fusedFromRotmat(const Eigen::Matrix3d& R);
FusedAngles fusedFromEuler(const EulerZYX& e);
FusedAngles fusedFromTilt(const TiltAngles& t);

/// Inverse of fusedFromQuat. Pitch/roll pairs with sin^2 + sin^2 > 1 do not exist; they are treated
/// as lying on the hemisphere boundary (alpha = pi/2). Result has w >= 0 unless alpha = pi.
Eigen::Quaterniond quatFromFused(const FusedAngles& f);
Eigen::Matrix3d rotmatFromFused(const FusedAngles& f);
EulerZYX eulerFromFused(const FusedAngles& f);

// --- Tilt angles ---------------------------------------------------------------------------------

TiltAngles tiltFromQuat(const Eigen::Quaterniond& q);
TiltAngles tiltFromRotmat(const Eigen::Matrix3d& R);
TiltAngles tiltFromEuler(const EulerZYX& e);
TiltAngles tiltFromFused(const FusedAngles& f);

Eigen::Quaterniond quatFromTilt(const TiltAngles& t);
Eigen::Matrix3d rotmatFromTilt(const TiltAngles& t);
EulerZYX eulerFromTilt(const TiltAngles& t);

}  // namespace stride::math
