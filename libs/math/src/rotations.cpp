#include "stride/math/rotations.hpp"

#include <cmath>
#include <numbers>

namespace stride::math {

double wrapAngle(double angle_rad) {
    // std::remainder is exact and gives [-pi, pi]; move the -pi end to +pi.
    double r = std::remainder(angle_rad, 2.0 * std::numbers::pi);
    if (r <= -std::numbers::pi) r += 2.0 * std::numbers::pi;
    return r;
}

Eigen::Quaterniond quatFromYaw(double yaw_rad) {
    const double h = 0.5 * yaw_rad;
    return {std::cos(h), 0.0, 0.0, std::sin(h)};
}

Eigen::Matrix3d rotmatFromQuat(const Eigen::Quaterniond& q) {
    return q.toRotationMatrix();
}

Eigen::Quaterniond quatFromRotmat(const Eigen::Matrix3d& R) {
    // Eigen uses the branch on the largest diagonal element (Shepperd), accurate for all R.
    Eigen::Quaterniond q(R);
    q.normalize();
    return canonicalQuat(q);
}

Eigen::Quaterniond quatFromEuler(const EulerZYX& e) {
    const double cy = std::cos(0.5 * e.yaw), sy = std::sin(0.5 * e.yaw);
    const double cp = std::cos(0.5 * e.pitch), sp = std::sin(0.5 * e.pitch);
    const double cr = std::cos(0.5 * e.roll), sr = std::sin(0.5 * e.roll);
    // q = qz(yaw) * qy(pitch) * qx(roll), expanded.
    return {cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr};
}

Eigen::Matrix3d rotmatFromEuler(const EulerZYX& e) {
    const double cy = std::cos(e.yaw), sy = std::sin(e.yaw);
    const double cp = std::cos(e.pitch), sp = std::sin(e.pitch);
    const double cr = std::cos(e.roll), sr = std::sin(e.roll);
    Eigen::Matrix3d R;
    R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    return R;
}

EulerZYX eulerFromRotmat(const Eigen::Matrix3d& R) {
    EulerZYX e;
    // Roll from the last row; at gimbal lock R21 = R22 = 0 and atan2(0, 0) = 0 picks roll 0.
    e.roll = wrapAngle(std::atan2(R(2, 1), R(2, 2)));
    // atan2 instead of asin(-R20): keeps full precision next to pitch = +-pi/2.
    e.pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
    // Yaw from R * Rx(roll)^T = Rz(yaw) * Ry(pitch), whose middle column is (-sin yaw, cos yaw, 0):
    // well conditioned everywhere, and consistent with the roll chosen above even at gimbal lock.
    const double c = std::cos(e.roll), s = std::sin(e.roll);
    e.yaw = wrapAngle(std::atan2(s * R(0, 2) - c * R(0, 1), c * R(1, 1) - s * R(1, 2)));
    return e;
}

EulerZYX eulerFromQuat(const Eigen::Quaterniond& q) {
    return eulerFromRotmat(q.toRotationMatrix());
}

Eigen::Quaterniond canonicalQuat(const Eigen::Quaterniond& q) {
    if (q.w() < 0.0) return {-q.w(), -q.x(), -q.y(), -q.z()};
    return q;
}

double rotationAngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Quaterniond d = a.conjugate() * b;
    return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

}  // namespace stride::math
