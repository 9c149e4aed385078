#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stride/gait/feedback_actions.hpp"

using namespace stride::gait;
using A = CorrectiveAction;
using T = FeedbackTerm;

TEST(FusedFeedbackVector, Eq8Order) {
    FusedFeedbackVector e;
    e.p = {1, 2};
    e.i = {3, 4};
    e.d = {5, 6};
    const auto v = e.vector();
    for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(v(k), k + 1.0);
    EXPECT_EQ(name(T::DSag), "d_sag");
    EXPECT_EQ(name(A::ComShiftLat), "com_shift_lat");
}

TEST(CorrectiveActionMixer, IsKaTimesE) {
    CorrectiveActionParams p;
    for (int r = 0; r < 10; ++r)
        for (int c = 0; c < 6; ++c) p.gains(r, c) = 0.1 * r - 0.05 * c + 0.01;
    FusedFeedbackVector e;
    e.p = {0.1, -0.2};
    e.i = {0.3, 0.05};
    e.d = {-0.4, 0.6};
    const CorrectiveActions u = CorrectiveActionMixer(p).compute(e);
    const Eigen::Matrix<double, 10, 1> ref = p.gains * e.vector();
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(u.u[k], ref(k), 1e-15);
}

TEST(CorrectiveActionMixer, DefaultsUseTheXs1Paths) {
    CorrectiveActionMixer m;
    EXPECT_DOUBLE_EQ(m.gain(A::ArmAngleSag, T::PSag), 2.1);
    EXPECT_DOUBLE_EQ(m.gain(A::ArmAngleSag, T::DSag), 2.4);
    EXPECT_DOUBLE_EQ(m.gain(A::ComShiftSag, T::ISag), 0.05);
    EXPECT_DOUBLE_EQ(m.gain(A::ComShiftLat, T::ILat), 0.05);
    EXPECT_DOUBLE_EQ(m.gain(A::HipAngleSag, T::PSag), 0.0);
    m.setGain(A::HipAngleSag, T::PSag, 0.1);
    EXPECT_DOUBLE_EQ(m.gain(A::HipAngleSag, T::PSag), 0.1);
}

TEST(CorrectiveActionMixer, DisabledAndPerActionSwitches) {
    CorrectiveActionParams p;
    p.gains.setConstant(1.0);
    FusedFeedbackVector e;
    e.p = {1, 1};
    p.action_enabled[static_cast<std::size_t>(A::HipAngleLat)] = false;
    const CorrectiveActions u = CorrectiveActionMixer(p).compute(e);
    EXPECT_EQ(u[A::HipAngleLat], 0.0);
    EXPECT_EQ(u[A::HipAngleSag], 2.0);
    p.enabled = false;
    const CorrectiveActions z = CorrectiveActionMixer(p).compute(e);
    for (double v : z.u) EXPECT_EQ(v, 0.0);
}

TEST(CorrectivePoseOffsets, SignsCorrectForwardAndRightLean) {
    // All gains positive: forward lean (theta > 0) and right lean (phi > 0) must produce offsets
    // that tilt the robot back and to the left (conventions in feedback_actions.hpp).
    CorrectiveActionParams p;
    p.gains.setZero();
    for (std::size_t a = 0; a < kCorrectiveActions; ++a) {
        const bool sag = (a % 2) == 1;
        p.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(sag ? T::PSag : T::PLat)) =
            1.0;
    }
    FusedFeedbackVector fwd;
    fwd.p = {0.0, 0.1};
    const CorrectivePoseOffsets o = toPoseOffsets(CorrectiveActionMixer(p).compute(fwd));
    EXPECT_GT(o.arm_angle_y_rad, 0.0);   // arms swing backwards
    EXPECT_GT(o.hip_angle_y_rad, 0.0);   // legs rotate back under the trunk: trunk tilts back
    EXPECT_GT(o.foot_angle_y_rad, 0.0);  // toes down: leans back
    EXPECT_GT(o.support_foot_angle_y_rad, 0.0);
    EXPECT_GT(o.foot_pos_x_m, 0.0);  // feet forward: CoM moves back over them
    EXPECT_EQ(o.arm_angle_x_rad, 0.0);
    EXPECT_EQ(o.foot_pos_y_m, 0.0);
    FusedFeedbackVector right;
    right.p = {0.1, 0.0};
    const CorrectivePoseOffsets r = toPoseOffsets(CorrectiveActionMixer(p).compute(right));
    EXPECT_GT(r.arm_angle_x_rad, 0.0);   // arms swing to the left
    EXPECT_GT(r.hip_angle_x_rad, 0.0);   // trunk tilts left relative to the feet
    EXPECT_GT(r.foot_angle_x_rad, 0.0);  // right foot edges down: leans left
    EXPECT_GT(r.support_foot_angle_x_rad, 0.0);
    EXPECT_LT(r.foot_pos_y_m, 0.0);  // feet to the right: CoM moves left
    EXPECT_EQ(r.foot_pos_x_m, 0.0);
}

TEST(SupportFootFade, NeverBothFeetAndFullInTheMiddle) {
    const SupportFootFadeParams p;
    double max_r = 0.0, max_l = 0.0;
    for (double mu = -std::numbers::pi; mu <= std::numbers::pi; mu += 1e-3) {
        const double l = supportFootFade(Leg::Left, mu, p), r = supportFootFade(Leg::Right, mu, p);
        EXPECT_GE(l, 0.0);
        EXPECT_LE(l, 1.0);
        EXPECT_TRUE(l == 0.0 || r == 0.0) << "mu " << mu;
        max_r = std::max(max_r, r);
        max_l = std::max(max_l, l);
    }
    EXPECT_DOUBLE_EQ(max_r, 1.0);
    EXPECT_DOUBLE_EQ(max_l, 1.0);
    // Right support in (0, pi): zero during the double support after touchdown, then linear.
    EXPECT_EQ(supportFootFade(Leg::Right, 0.3, p), 0.0);
    EXPECT_NEAR(supportFootFade(Leg::Right, 0.6 + 0.25, p), 0.5, 1e-12);
    EXPECT_NEAR(supportFootFade(Leg::Right, 1.6, p), 1.0, 1e-12);
    EXPECT_NEAR(supportFootFade(Leg::Right, std::numbers::pi - 0.1, p), 0.2, 1e-12);
    EXPECT_EQ(supportFootFade(Leg::Right, -1.0, p), 0.0);
    // Left mirrors right by half a cycle, for any wrapping of mu.
    for (double mu : {0.7, 1.2, 2.9})
        EXPECT_NEAR(supportFootFade(Leg::Left, mu - std::numbers::pi, p),
                    supportFootFade(Leg::Right, mu, p), 1e-12);
    EXPECT_NEAR(supportFootFade(Leg::Right, 1.2 + 4 * std::numbers::pi, p),
                supportFootFade(Leg::Right, 1.2, p), 1e-9);
}

TEST(SupportFootFade, FadeClampedToHalfTheWindow) {
    SupportFootFadeParams p;
    p.double_support_phase_rad = 0.6;
    p.fade_phase_rad = 10.0;
    const double mid = 0.5 * (0.6 + std::numbers::pi);
    EXPECT_NEAR(supportFootFade(Leg::Right, mid, p), 1.0, 1e-12);
    EXPECT_LT(supportFootFade(Leg::Right, mid - 0.3, p), 1.0);
}
