// Limits on the final abstract pose of the central pattern generated gait.
//
// Soft saturation (fused-angle paper §III-C, eq. 10): "smooth saturation is applied to the final
// abstract arm angles, leg angles, foot angles, and inverse kinematic adjustments to the CoM", so
// that whatever the waveforms and the feedback add, the pose stays within suitable joint limits
// with a C1 transfer function (no self-disturbance at the limit, unlike a hard clamp).
//
// Straight-knee clamp: Stride's extension is signed (pose_spaces.hpp: a negative eta maps to a
// hyperextended knee so that the conversions are bijections); the gait itself must never command
// a hyperextended knee (eta = -0.05 would be a knee of -0.635 rad, far beyond the kid robot's
// -0.05 rad stop). The final leg extension is therefore softly coerced into [0, 1]: 0 is the
// straight knee.
//
// Limits are given for the left limbs; the right limbs' lateral (x) and yaw (z) limits are
// mirrored (negated and swapped), as the halt pose is. Defaults are generous: they sit inside the
// kid robot's joint ranges and outside anything the open-loop gait commands for |v_g| <= 1 with a
// step offset of up to 0.6 (tests/unit/gait/test_pose_limits.cpp checks that they do not bite
// there), so they only act on large feedback offsets.
#pragma once

#include "stride/gait/pose_spaces.hpp"

namespace stride::gait {

/// A (lo, hi) range with its eq. (10) buffer: identity on [lo + b, hi - b].
struct SoftRange {
    double lo = -1.0, hi = 1.0;
};

struct PoseLimitParams {
    /// Soft saturation of the final abstract leg, foot and arm angles and of the CoM shift
    /// (eq. 10). False: the angles are passed through unchanged.
    bool soft_saturation = true;
    double angle_buffer_rad = 0.1;  ///< b of eq. (10) for every angle (the authors' 0.1 rad)
    // Left-limb ranges (rad). Kid robot joint ranges (left): hip yaw [-0.8, 0.8], hip roll
    // [-0.4, 0.8], ankle pitch [-1.2, 1.0], ankle roll [-0.6, 0.6].
    SoftRange leg_angle_x_rad{-0.3, 0.6};   ///< + = outwards
    SoftRange leg_angle_y_rad{-0.8, 0.8};   ///< + = feet backwards
    SoftRange leg_angle_z_rad{-0.5, 0.5};   ///< + = toes outwards
    SoftRange foot_angle_x_rad{-0.4, 0.4};  ///< the authors' +-0.4
    SoftRange foot_angle_y_rad{-0.5, 0.5};
    SoftRange arm_angle_x_rad{-0.2, 0.9};  ///< + = outwards
    SoftRange arm_angle_y_rad{-1.0, 1.0};
    /// The inverse kinematic CoM shift (the feedback's foot position offsets, x and y), m.
    double com_shift_max_m = 0.04;
    double com_shift_buffer_m = 0.01;
    /// Coerce the final leg extension into [0, 1] (a straight knee at most). False: a negative
    /// extension hyperextends the knee.
    bool straight_knee_clamp = true;
    /// b of eq. (10) at the straight-knee end (C1); 0 makes it a hard clamp. Small: eta is
    /// quadratic in the knee angle, 0.005 changes the leg length by < 2 mm.
    double extension_buffer = 0.005;

    template <class V>
    void describe(V& v) {
        v.flag("soft_saturation", soft_saturation, "eq. (10) soft saturation of the final pose");
        v.param("angle_buffer_rad", angle_buffer_rad, {0.0, 0.5}, "rad", "eq. (10) buffer b");
        v.param("leg_angle_x_min_rad", leg_angle_x_rad.lo, {-1.0, 1.0}, "rad",
                "lower limit of the leg angle x (left leg, + = outwards)");
        v.param("leg_angle_x_max_rad", leg_angle_x_rad.hi, {-1.0, 1.0}, "rad",
                "upper limit of the leg angle x (left leg, + = outwards)");
        v.param("leg_angle_y_min_rad", leg_angle_y_rad.lo, {-1.5, 1.5}, "rad",
                "lower limit of the leg angle y (+ = feet backwards)");
        v.param("leg_angle_y_max_rad", leg_angle_y_rad.hi, {-1.5, 1.5}, "rad",
                "upper limit of the leg angle y (+ = feet backwards)");
        v.param("leg_angle_z_min_rad", leg_angle_z_rad.lo, {-1.0, 1.0}, "rad",
                "lower limit of the leg angle z (left leg, + = toes outwards)");
        v.param("leg_angle_z_max_rad", leg_angle_z_rad.hi, {-1.0, 1.0}, "rad",
                "upper limit of the leg angle z (left leg, + = toes outwards)");
        v.param("foot_angle_x_min_rad", foot_angle_x_rad.lo, {-1.0, 1.0}, "rad",
                "lower limit of the foot angle x (left leg)");
        v.param("foot_angle_x_max_rad", foot_angle_x_rad.hi, {-1.0, 1.0}, "rad",
                "upper limit of the foot angle x (left leg)");
        v.param("foot_angle_y_min_rad", foot_angle_y_rad.lo, {-1.0, 1.0}, "rad",
                "lower limit of the foot angle y");
        v.param("foot_angle_y_max_rad", foot_angle_y_rad.hi, {-1.0, 1.0}, "rad",
                "upper limit of the foot angle y");
        v.param("arm_angle_x_min_rad", arm_angle_x_rad.lo, {-1.0, 1.5}, "rad",
                "lower limit of the arm angle x (left arm, + = outwards)");
        v.param("arm_angle_x_max_rad", arm_angle_x_rad.hi, {-1.0, 1.5}, "rad",
                "upper limit of the arm angle x (left arm, + = outwards)");
        v.param("arm_angle_y_min_rad", arm_angle_y_rad.lo, {-2.0, 2.0}, "rad",
                "lower limit of the arm angle y");
        v.param("arm_angle_y_max_rad", arm_angle_y_rad.hi, {-2.0, 2.0}, "rad",
                "upper limit of the arm angle y");
        v.param("com_shift_max_m", com_shift_max_m, {0.0, 0.2}, "m",
                "bound of the feedback's foot position offsets (CoM shift), per axis");
        v.param("com_shift_buffer_m", com_shift_buffer_m, {0.0, 0.1}, "m",
                "eq. (10) buffer of the CoM shift");
        v.flag("straight_knee_clamp", straight_knee_clamp,
               "final leg extension coerced into [0, 1] (no hyperextended knee)");
        v.param("extension_buffer", extension_buffer, {0.0, 0.1}, "1",
                "eq. (10) buffer at the straight knee (0: hard clamp)");
    }
};

/// The leg pose with its angles softly saturated (eq. 10) and its extension clamped to a straight
/// knee, each as enabled; `side` mirrors the left-limb x and z limits for the right leg.
AbstractLegPose limitPose(const AbstractLegPose& leg, LimbSide side, const PoseLimitParams& p);
AbstractArmPose limitPose(const AbstractArmPose& arm, LimbSide side, const PoseLimitParams& p);
AbstractPose limitPose(const AbstractPose& pose, const PoseLimitParams& p);
/// An inverse kinematic CoM shift (m, either axis) softly saturated to +-com_shift_max_m.
double limitComShift(double shift_m, const PoseLimitParams& p);

}  // namespace stride::gait
