// Limits on the final abstract pose (pose_limits.hpp): soft saturation of the angles and of the
// CoM shift (fused-angle paper eq. 10) and the straight-knee clamp, on their own and inside the
// CPG (the defaults must not bite in normal walking, and must bound large feedback offsets).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kid_legs.hpp"
#include "stride/common/params.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/pose_limits.hpp"

using namespace stride;
using namespace stride::gait;
using stride::gait::test::legs;

namespace {

// Largest |difference| between two abstract poses over all angles and extensions.
double maxDifference(const AbstractPose& a, const AbstractPose& b) {
    auto leg = [](const AbstractLegPose& x, const AbstractLegPose& y) {
        return std::max({std::fabs(x.extension - y.extension), std::fabs(x.angle_x - y.angle_x),
                         std::fabs(x.angle_y - y.angle_y), std::fabs(x.angle_z - y.angle_z),
                         std::fabs(x.foot_angle_x - y.foot_angle_x),
                         std::fabs(x.foot_angle_y - y.foot_angle_y)});
    };
    auto arm = [](const AbstractArmPose& x, const AbstractArmPose& y) {
        return std::max({std::fabs(x.extension - y.extension), std::fabs(x.angle_x - y.angle_x),
                         std::fabs(x.angle_y - y.angle_y)});
    };
    return std::max({leg(a.left_leg, b.left_leg), leg(a.right_leg, b.right_leg),
                     arm(a.left_arm, b.left_arm), arm(a.right_arm, b.right_arm)});
}

}  // namespace

TEST(PoseLimits, SoftSaturationIsTheIdentityInsideAndC1AndBoundedOutside) {
    const PoseLimitParams p;
    const double b = p.angle_buffer_rad;
    for (const LimbSide side : {LimbSide::kLeft, LimbSide::kRight}) {
        const double s = side == LimbSide::kLeft ? 1.0 : -1.0;
        // Left hip roll range [-0.3, 0.6]; the right leg's is mirrored to [-0.6, 0.3].
        const double lo = side == LimbSide::kLeft ? p.leg_angle_x_rad.lo : -p.leg_angle_x_rad.hi;
        const double hi = side == LimbSide::kLeft ? p.leg_angle_x_rad.hi : -p.leg_angle_x_rad.lo;
        double prev = -1e9, prev_slope = -1.0;
        const double h = 1e-4;
        for (double x = -3.0; x <= 3.0; x += h) {
            AbstractLegPose l;
            l.extension = 0.1;
            l.angle_x = x;
            const double y = limitPose(l, side, p).angle_x;
            EXPECT_GT(y, lo) << x;
            EXPECT_LT(y, hi) << x;
            if (x >= lo + b && x <= hi - b) {
                EXPECT_DOUBLE_EQ(y, x);
            }
            if (prev > -1e9) {
                const double slope = (y - prev) / h;
                EXPECT_GE(slope, 0.0) << "monotonic at " << x;
                EXPECT_LE(slope, 1.0 + 1e-6) << x;
                if (prev_slope >= 0.0) {
                    EXPECT_NEAR(slope, prev_slope, 5e-3) << "slope jumps at " << x;  // C1
                }
                prev_slope = slope;
            }
            prev = y;
        }
        // A far-out value lands within a buffer's e^-k of the limit, on the mirrored side.
        AbstractLegPose l;
        l.angle_x = s * 5.0;
        EXPECT_NEAR(limitPose(l, side, p).angle_x, s * p.leg_angle_x_rad.hi, 1e-6);
    }
    // Every saturated field: far beyond both limits ends up within (lo, hi).
    AbstractPose big;
    for (AbstractLegPose* l : {&big.left_leg, &big.right_leg})
        *l = AbstractLegPose{0.2, 9.0, 9.0, 9.0, 9.0, 9.0};
    for (AbstractArmPose* a : {&big.left_arm, &big.right_arm}) *a = AbstractArmPose{0.2, 9.0, 9.0};
    const AbstractPose lim = limitPose(big, p);
    EXPECT_NEAR(lim.left_leg.angle_y, p.leg_angle_y_rad.hi, 1e-9);
    EXPECT_NEAR(lim.left_leg.angle_z, p.leg_angle_z_rad.hi, 1e-9);
    EXPECT_NEAR(lim.right_leg.angle_z, -p.leg_angle_z_rad.lo, 1e-9);
    EXPECT_NEAR(lim.left_leg.foot_angle_x, p.foot_angle_x_rad.hi, 1e-9);
    EXPECT_NEAR(lim.left_leg.foot_angle_y, p.foot_angle_y_rad.hi, 1e-9);
    EXPECT_NEAR(lim.left_arm.angle_x, p.arm_angle_x_rad.hi, 1e-9);
    EXPECT_NEAR(lim.right_arm.angle_x, -p.arm_angle_x_rad.lo, 1e-9);
    EXPECT_NEAR(lim.right_arm.angle_y, p.arm_angle_y_rad.hi, 1e-9);
    EXPECT_EQ(lim.left_leg.extension, 0.2);  // extensions are not saturated, only clamped at 0
    EXPECT_EQ(lim.left_arm.extension, 0.2);
    // Disabled: unchanged.
    PoseLimitParams off = p;
    off.soft_saturation = false;
    EXPECT_EQ(maxDifference(limitPose(big, off), big), 0.0);
    // The CoM shift: identity inside, +-com_shift_max_m at most.
    EXPECT_EQ(limitComShift(0.01, p), 0.01);
    EXPECT_LT(limitComShift(0.08, p), p.com_shift_max_m);
    EXPECT_GT(limitComShift(0.08, p), p.com_shift_max_m - 1e-3);
    EXPECT_GT(limitComShift(-0.08, p), -p.com_shift_max_m);
}

TEST(PoseLimits, StraightKneeClampKeepsANegativeExtensionFromHyperextendingTheKnee) {
    PoseLimitParams p;
    AbstractLegPose l;
    l.extension = -0.05;
    // Unclamped: the signed extension of pose_spaces.hpp, a knee of -0.635 rad (beyond the kid
    // robot's -0.05 rad stop).
    p.straight_knee_clamp = false;
    EXPECT_NEAR(toJoint(limitPose(l, LimbSide::kLeft, p)).knee_pitch, -0.635, 1e-3);
    p.straight_knee_clamp = true;
    for (const double buffer : {0.0, 0.005}) {
        p.extension_buffer = buffer;
        for (double eta = -1.0; eta <= 0.2; eta += 1e-3) {
            l.extension = eta;
            const double knee = toJoint(limitPose(l, LimbSide::kRight, p)).knee_pitch;
            EXPECT_GE(knee, 0.0) << "eta " << eta << " buffer " << buffer;
            if (eta >= buffer) {
                EXPECT_DOUBLE_EQ(limitPose(l, LimbSide::kRight, p).extension, eta);
            }
        }
    }
    // With the buffer the clamp is C1: slope continuous at the buffer edge and approaching 0.
    p.extension_buffer = 0.005;
    auto ext = [&](double eta) {
        l.extension = eta;
        return limitPose(l, LimbSide::kLeft, p).extension;
    };
    const double h = 1e-7, e = p.extension_buffer;
    EXPECT_NEAR((ext(e + h) - ext(e)) / h, (ext(e) - ext(e - h)) / h, 1e-4);
    EXPECT_LT((ext(-0.05) - ext(-0.05 - h)) / h, 1e-3);
}

TEST(PoseLimits, DefaultsDoNotBiteInNormalWalking) {
    // The open-loop CPG over every phase, a grid of gait commands up to |v_g| = 1, with step
    // offsets up to the follower's 0.6 on top and the largest velocity + acceleration lean
    // (0.04 + 0.1 * 0.5 rad): the limited pose is the unlimited one.
    CpgParams with;
    CpgParams without = with;
    without.limits.soft_saturation = false;
    without.limits.straight_knee_clamp = false;
    const Cpg a(with, legs().left, legs().right), u(without, legs().left, legs().right);
    double worst = 0.0;
    int n = 0;
    for (double gx = -1.0; gx <= 1.0; gx += 0.25)
        for (double gy = -1.0; gy <= 1.0; gy += 0.25)
            for (double gz = -1.0; gz <= 1.0; gz += 0.25) {
                const double norm = std::sqrt(gx * gx + gy * gy + gz * gz);
                if (norm > 1.0 + 1e-9) continue;
                for (const double off : {-0.6, 0.0, 0.6}) {
                    const GaitCommand g{gx + off, gy + off * (gy >= 0 ? 1 : -1), gz};
                    for (const double lean : {-0.09, 0.0, 0.09})
                        for (double mu = -std::numbers::pi; mu < std::numbers::pi; mu += 0.05) {
                            worst = std::max(
                                worst, maxDifference(a.abstractPose(mu, g, 1.0, 0.0, lean, {}),
                                                     u.abstractPose(mu, g, 1.0, 0.0, lean, {})));
                            ++n;
                        }
                }
            }
    EXPECT_GT(n, 10000);
    EXPECT_EQ(worst, 0.0) << "a default limit bites in open-loop walking";
}

TEST(PoseLimits, TheCpgSaturatesLargeFeedbackOffsetsSmoothly) {
    CpgParams p;
    const Cpg cpg(p, legs().left, legs().right);
    CpgParams off = p;
    off.limits.soft_saturation = false;
    const Cpg raw(off, legs().left, legs().right);
    // A sagittal hip angle offset sweeping to 2 rad: the leg angle y saturates below the limit,
    // continuously and C1 in the offset, while the unlimited one follows the offset.
    double prev = 0.0, prev_slope = 1.0;
    const double h = 1e-3;
    for (double o = 0.0; o <= 2.0; o += h) {
        CpgFeedbackInput fb;
        fb.offsets.hip_angle_y_rad = o;
        const double y = cpg.abstractPose(0.3, {0.5, 0, 0}, 1.0, 0, 0, fb).left_leg.angle_y;
        EXPECT_LT(y, p.limits.leg_angle_y_rad.hi);
        if (o > 0.0) {
            const double slope = (y - prev) / h;
            EXPECT_NEAR(slope, prev_slope, 0.02) << o;
            prev_slope = slope;
        }
        prev = y;
    }
    CpgFeedbackInput fb;
    fb.offsets.hip_angle_y_rad = 2.0;
    EXPECT_GT(raw.abstractPose(0.3, {0.5, 0, 0}, 1.0, 0, 0, fb).left_leg.angle_y, 1.5);
    // A negative halt extension (or anything else driving eta below 0) gives a straight knee.
    CpgParams neg = p;
    neg.halt.leg_extension = -0.05;
    Cpg straight(neg, legs().left, legs().right);
    EXPECT_GE(straight.output().joint.left_leg.knee_pitch, 0.0);
    EXPECT_GE(straight.output().joint.right_leg.knee_pitch, 0.0);
    for (int i = 0; i < 600; ++i) {
        const auto& o = straight.update(true, {0.5, 0, 0}, 0.005);
        ASSERT_GE(o.joint.left_leg.knee_pitch, 0.0) << i;
        ASSERT_GE(o.joint.right_leg.knee_pitch, 0.0) << i;
    }
    neg.limits.straight_knee_clamp = false;
    Cpg hyper(neg, legs().left, legs().right);
    EXPECT_NEAR(hyper.output().joint.left_leg.knee_pitch, -0.635, 1e-3);
    // The CoM shift (foot position offsets) is bounded too.
    CpgFeedbackInput shift;
    shift.offsets.foot_pos_x_m = 0.06;  // 2 buffers beyond the limit
    Cpg c1(p, legs().left, legs().right), c0(p, legs().left, legs().right);
    for (int i = 0; i < 300; ++i) {
        c1.update(true, {}, 0.005, shift);
        c0.update(true, {}, 0.005);
    }
    const double dx = c1.output().left_foot.foot_pos.x() - c0.output().left_foot.foot_pos.x();
    EXPECT_GT(dx, 0.9 * p.limits.com_shift_max_m);
    EXPECT_LT(dx, p.limits.com_shift_max_m);
}

TEST(PoseLimits, EveryParameterIsDeclaredOnce) {
    const auto table = common::paramTable<PoseLimitParams>();
    EXPECT_EQ(table.size(), 20u);
    for (const auto& row : table) EXPECT_FALSE(row.doc.empty()) << row.name;
}
