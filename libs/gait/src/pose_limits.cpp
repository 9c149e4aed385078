#include "stride/gait/pose_limits.hpp"

#include "stride/math/smooth.hpp"

namespace stride::gait {
namespace {

// A left-limb range for `side`: the right limbs' lateral and yaw angles are the left's negated.
SoftRange sided(const SoftRange& r, LimbSide side) {
    return side == LimbSide::kLeft ? r : SoftRange{-r.hi, -r.lo};
}

double soft(double x, const SoftRange& r, double buffer) {
    return math::coerceSoft(x, r.lo, r.hi, buffer);  // eq. (10)
}

}  // namespace

AbstractLegPose limitPose(const AbstractLegPose& leg, LimbSide side, const PoseLimitParams& p) {
    AbstractLegPose l = leg;
    if (p.soft_saturation) {
        const double b = p.angle_buffer_rad;
        l.angle_x = soft(l.angle_x, sided(p.leg_angle_x_rad, side), b);
        l.angle_y = soft(l.angle_y, p.leg_angle_y_rad, b);
        l.angle_z = soft(l.angle_z, sided(p.leg_angle_z_rad, side), b);
        l.foot_angle_x = soft(l.foot_angle_x, sided(p.foot_angle_x_rad, side), b);
        l.foot_angle_y = soft(l.foot_angle_y, p.foot_angle_y_rad, b);
    }
    if (p.straight_knee_clamp) l.extension = soft(l.extension, {0.0, 1.0}, p.extension_buffer);
    return l;
}

AbstractArmPose limitPose(const AbstractArmPose& arm, LimbSide side, const PoseLimitParams& p) {
    AbstractArmPose a = arm;
    if (!p.soft_saturation) return a;
    a.angle_x = soft(a.angle_x, sided(p.arm_angle_x_rad, side), p.angle_buffer_rad);
    a.angle_y = soft(a.angle_y, p.arm_angle_y_rad, p.angle_buffer_rad);
    return a;
}

AbstractPose limitPose(const AbstractPose& pose, const PoseLimitParams& p) {
    return AbstractPose{limitPose(pose.left_leg, LimbSide::kLeft, p),
                        limitPose(pose.right_leg, LimbSide::kRight, p),
                        limitPose(pose.left_arm, LimbSide::kLeft, p),
                        limitPose(pose.right_arm, LimbSide::kRight, p)};
}

double limitComShift(double shift_m, const PoseLimitParams& p) {
    if (!p.soft_saturation) return shift_m;
    return soft(shift_m, {-p.com_shift_max_m, p.com_shift_max_m}, p.com_shift_buffer_m);
}

}  // namespace stride::gait
