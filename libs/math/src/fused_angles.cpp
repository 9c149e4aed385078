#include "stride/math/fused_angles.hpp"

#include <cmath>

namespace stride::math {
namespace {

struct GammaAlpha {
    double gamma = 0.0;
    double alpha = 0.0;
};

// Tilt axis angle and tilt angle from the sines and cosines of fused pitch and roll.
// sin(alpha)^2 = sin^2 theta + sin^2 phi; the sign of cos(alpha) is the hemisphere. 1 - sin^2 theta
// - sin^2 phi is evaluated as cos^2 theta - sin^2 phi (or the mirror form) factored into
// (c - s)(c + s), choosing the form whose cancellation is smallest: the larger of the two angles
// gives its cosine, which is then the small, accurate term. This keeps the rounding loss at the
// hemisphere boundary down to what the representation itself imposes (see the header).
GammaAlpha gammaAlphaFromFused(double s_theta, double c_theta, double s_phi, double c_phi,
                               bool hemi) {
    const double as_theta = std::fabs(s_theta), as_phi = std::fabs(s_phi);
    const double sin_alpha = std::sqrt(s_theta * s_theta + s_phi * s_phi);
    const double cos2_alpha = as_theta >= as_phi ? (c_theta - as_phi) * (c_theta + as_phi)
                                                 : (c_phi - as_theta) * (c_phi + as_theta);
    // Negative only for pitch/roll pairs that do not exist: put them on the boundary.
    double cos_alpha = cos2_alpha > 0.0 ? std::sqrt(cos2_alpha) : 0.0;
    if (!hemi) cos_alpha = -cos_alpha;
    GammaAlpha r;
    r.alpha = std::atan2(sin_alpha, cos_alpha);
    r.gamma = sin_alpha > 0.0 ? wrapAngle(std::atan2(s_theta, s_phi)) : 0.0;
    return r;
}

}  // namespace

// --- Fused yaw -----------------------------------------------------------------------------------

double fusedYawOfQuat(const Eigen::Quaterniond& q) {
    return wrapAngle(2.0 * std::atan2(q.z(), q.w()));
}

double fusedYawOfRotmat(const Eigen::Matrix3d& R) {
    // psi = 2 atan2(z, w). Each branch computes k * (z, w) for the quaternion component k of
    // largest magnitude (k != 0, so the ratio is well conditioned); the sign of k only adds 2 pi.
    //   4w(z, w) = (R10 - R01, 1 + tr)        4x(z, w) = (R02 + R20, R21 - R12)
    //   4y(z, w) = (R12 + R21, R02 - R20)     4z(z, w) = (1 - R00 - R11 + R22, R10 - R01)
    const double tr = R(0, 0) + R(1, 1) + R(2, 2);
    double yz, yw;
    if (tr >= 0.0) {
        yz = R(1, 0) - R(0, 1);
        yw = 1.0 + tr;
    } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
        yz = R(0, 2) + R(2, 0);
        yw = R(2, 1) - R(1, 2);
    } else if (R(1, 1) >= R(2, 2)) {
        yz = R(1, 2) + R(2, 1);
        yw = R(0, 2) - R(2, 0);
    } else {
        yz = 1.0 - R(0, 0) - R(1, 1) + R(2, 2);
        yw = R(1, 0) - R(0, 1);
    }
    return wrapAngle(2.0 * std::atan2(yz, yw));
}

Eigen::Quaterniond removeFusedYaw(const Eigen::Quaterniond& q) {
    // q = qz(psi) * q_tilt with cos(psi/2) = w/n, sin(psi/2) = z/n, n = |(w, z)| = cos(alpha/2):
    // q_tilt = (n, Re, Im, 0) with Re + i Im = (x + i y) * (w - i z) / n.
    const double n = std::hypot(q.w(), q.z());
    if (n == 0.0) {
        // alpha = pi: fused yaw is taken as 0, so q already is its tilt.
        const double m = std::hypot(q.x(), q.y());
        return {0.0, q.x() / m, q.y() / m, 0.0};
    }
    return {n, (q.x() * q.w() + q.y() * q.z()) / n, (q.y() * q.w() - q.x() * q.z()) / n, 0.0};
}

Eigen::Matrix3d removeFusedYaw(const Eigen::Matrix3d& R) {
    return quatFromYaw(-fusedYawOfRotmat(R)).toRotationMatrix() * R;
}

Eigen::Quaterniond withFusedYaw(const Eigen::Quaterniond& q, double fused_yaw_rad) {
    return quatFromYaw(fused_yaw_rad) * removeFusedYaw(q);
}

// --- Tilt quaternions ----------------------------------------------------------------------------

Eigen::Quaterniond quatFromTilt(double tilt_axis_angle_rad, double tilt_angle_rad) {
    const double ha = 0.5 * tilt_angle_rad;
    const double s = std::sin(ha);
    return {std::cos(ha), s * std::cos(tilt_axis_angle_rad), s * std::sin(tilt_axis_angle_rad),
            0.0};
}

Eigen::Quaterniond tiltQuatFromUpVector(const Eigen::Vector3d& up_in_body) {
    // Shortest arc taking the body vector z_G to world z: (1 + z_G . e_z, z_G x e_z), normalised.
    // Its axis is horizontal, so it is a pure tilt. Near z_G = -e_z the 1 + z term vanishes but the
    // vector part carries the axis with full relative precision.
    const Eigen::Vector3d zg = up_in_body.normalized();
    Eigen::Quaterniond q(1.0 + zg.z(), zg.y(), -zg.x(), 0.0);
    const double n = q.norm();
    if (!(n > 0.0)) return {0.0, 1.0, 0.0, 0.0};
    q.coeffs() /= n;
    return q;
}

// --- Fused angles --------------------------------------------------------------------------------

FusedAngles fusedFromQuat(const Eigen::Quaterniond& q) {
    const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
    FusedAngles f;
    f.fused_yaw = fusedYawOfQuat(q);
    // sin(theta) = -R20, cos(theta) = |(R00, R10)|; atan2 keeps full precision at +-pi/2 where an
    // asin of -R20 would lose half the digits.
    const double s_theta = 2.0 * (w * y - x * z);
    const double c_theta = std::hypot(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z));
    f.fused_pitch = std::atan2(s_theta, c_theta);
    // sin(phi) = R21, cos(phi) = |(R01, R11)|.
    const double s_phi = 2.0 * (y * z + w * x);
    const double c_phi = std::hypot(2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z));
    f.fused_roll = std::atan2(s_phi, c_phi);
    f.hemi = 0.5 - (x * x + y * y) >= 0.0;  // R22 >= 0
    return f;
}

FusedAngles fusedFromRotmat(const Eigen::Matrix3d& R) {
    FusedAngles f;
    f.fused_yaw = fusedYawOfRotmat(R);
    f.fused_pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
    f.fused_roll = std::atan2(R(2, 1), std::hypot(R(0, 1), R(1, 1)));
    f.hemi = R(2, 2) >= 0.0;
    return f;
}

FusedAngles fusedFromEuler(const EulerZYX& e) {
    return fusedFromQuat(quatFromEuler(e));
}

FusedAngles fusedFromTilt(const TiltAngles& t) {
    const double sa = std::sin(t.tilt_angle), ca = std::cos(t.tilt_angle);
    const double s_theta = sa * std::sin(t.tilt_axis_angle);
    const double s_phi = sa * std::cos(t.tilt_axis_angle);
    FusedAngles f;
    f.fused_yaw = wrapAngle(t.fused_yaw);
    // cos^2 theta = 1 - sin^2 theta = cos^2 alpha + sin^2 phi, free of cancellation.
    f.fused_pitch = std::atan2(s_theta, std::sqrt(ca * ca + s_phi * s_phi));
    f.fused_roll = std::atan2(s_phi, std::sqrt(ca * ca + s_theta * s_theta));
    f.hemi = ca >= 0.0;
    return f;
}

Eigen::Quaterniond quatFromFused(const FusedAngles& f) {
    return quatFromTilt(tiltFromFused(f));
}

Eigen::Matrix3d rotmatFromFused(const FusedAngles& f) {
    return quatFromFused(f).toRotationMatrix();
}

EulerZYX eulerFromFused(const FusedAngles& f) {
    return eulerFromQuat(quatFromFused(f));
}

// --- Tilt angles ---------------------------------------------------------------------------------

TiltAngles tiltFromQuat(const Eigen::Quaterniond& q) {
    const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
    TiltAngles t;
    t.fused_yaw = fusedYawOfQuat(q);
    // sin(alpha/2) = |(x, y)|, cos(alpha/2) = |(w, z)|.
    const double sxy = std::hypot(x, y);
    t.tilt_angle = 2.0 * std::atan2(sxy, std::hypot(w, z));
    // (sin phi, sin theta) = 2 (w - i z)(x + i y) is proportional to (cos gamma, sin gamma).
    t.tilt_axis_angle = sxy > 0.0 ? wrapAngle(std::atan2(w * y - x * z, w * x + y * z)) : 0.0;
    return t;
}

TiltAngles tiltFromRotmat(const Eigen::Matrix3d& R) {
    TiltAngles t;
    t.fused_yaw = fusedYawOfRotmat(R);
    const double s = std::hypot(R(2, 0), R(2, 1));
    t.tilt_angle = std::atan2(s, R(2, 2));
    t.tilt_axis_angle = s > 0.0 ? wrapAngle(std::atan2(-R(2, 0), R(2, 1))) : 0.0;
    return t;
}

TiltAngles tiltFromEuler(const EulerZYX& e) {
    return tiltFromQuat(quatFromEuler(e));
}

TiltAngles tiltFromFused(const FusedAngles& f) {
    const double s_theta = std::sin(f.fused_pitch), c_theta = std::cos(f.fused_pitch);
    const double s_phi = std::sin(f.fused_roll), c_phi = std::cos(f.fused_roll);
    const GammaAlpha ga = gammaAlphaFromFused(s_theta, c_theta, s_phi, c_phi, f.hemi);
    TiltAngles t;
    t.fused_yaw = wrapAngle(f.fused_yaw);
    t.tilt_axis_angle = ga.gamma;
    t.tilt_angle = ga.alpha;
    return t;
}

Eigen::Quaterniond quatFromTilt(const TiltAngles& t) {
    const double ha = 0.5 * t.tilt_angle, hpsi = 0.5 * t.fused_yaw;
    const double ca = std::cos(ha), sa = std::sin(ha);
    const double b = t.tilt_axis_angle + hpsi;
    return {ca * std::cos(hpsi), sa * std::cos(b), sa * std::sin(b), ca * std::sin(hpsi)};
}

Eigen::Matrix3d rotmatFromTilt(const TiltAngles& t) {
    return quatFromTilt(t).toRotationMatrix();
}

EulerZYX eulerFromTilt(const TiltAngles& t) {
    return eulerFromQuat(quatFromTilt(t));
}

}  // namespace stride::math
