// ActionExcitation (tuning, fused-angle paper §VI): the multisine reaches exactly the chosen
// activation, runs on its own clock only while walking steadily, and is zero when disabled.
#include <gtest/gtest.h>

#include "stride/gait/feedback_excitation.hpp"
#include "stride/gait/feedback_pipeline.hpp"

using namespace stride::gait;

namespace {
ActionExcitationParams excitationOn() {
    ActionExcitationParams p;
    p.enabled = true;
    p.action = CorrectiveAction::HipAngleSag;
    p.start_after_s = 0.5;
    p.signal.peak_amplitude = 0.1;
    p.signal.ramp_in_s = 0.0;
    return p;
}
}  // namespace

TEST(ActionExcitation, FollowsTheMultisineOnItsOwnClock) {
    const auto p = excitationOn();
    ActionExcitation ex(p);
    const stride::math::MultisineExcitation signal(p.signal);
    EXPECT_EQ(ex.update(0.01, false), 0.0);  // not walking: the clock stands still
    double t = 0.0, peak = 0.0;
    for (int k = 0; k < 3000; ++k) {
        const bool active = k % 7 != 3;  // gaps of inactivity do not advance the signal
        const double u = ex.update(0.01, active);
        if (!active) {
            EXPECT_EQ(u, 0.0);
            continue;
        }
        t += 0.01;
        const double expected = t < p.start_after_s ? 0.0 : signal.value(t - p.start_after_s);
        ASSERT_NEAR(u, expected, 1e-12) << "at k = " << k;
        peak = std::max(peak, std::abs(u));
    }
    EXPECT_GT(peak, 0.09);
    EXPECT_LE(peak, 0.1 + 1e-9);
}

TEST(ActionExcitation, AddsToTheChosenActionOnly) {
    ActionExcitation ex(excitationOn());
    for (int k = 0; k < 100; ++k) ex.update(0.01, true);
    ASSERT_NE(ex.value(), 0.0);
    CorrectiveActions u;
    u[CorrectiveAction::HipAngleSag] = 0.25;
    ex.apply(u);
    for (std::size_t a = 0; a < kCorrectiveActions; ++a) {
        const auto action = static_cast<CorrectiveAction>(a);
        EXPECT_EQ(u[action], action == CorrectiveAction::HipAngleSag ? 0.25 + ex.value() : 0.0);
    }
}

TEST(ActionExcitation, DisabledIsExactlyZeroAndBadInputThrows) {
    auto p = excitationOn();
    p.enabled = false;
    ActionExcitation ex(p);
    for (int k = 0; k < 200; ++k) EXPECT_EQ(ex.update(0.01, true), 0.0);
    CorrectiveActions u;
    ex.apply(u);
    EXPECT_EQ(u[CorrectiveAction::HipAngleSag], 0.0);
    p.start_after_s = -1.0;
    EXPECT_THROW(ActionExcitation{p}, std::invalid_argument);
}

// In the pipeline the excitation reaches the activation and the pose offset even with the
// corrective actions (K_a) switched off: identification excites the open loop.
TEST(ActionExcitation, ReachesThePoseOffsetsThroughThePipeline) {
    FusedAngleFeedbackParams fp;
    fp.actions.enabled = false;
    fp.timing.enabled = false;
    fp.virtual_slope.enabled = false;
    fp.excitation = excitationOn();
    fp.excitation.action = CorrectiveAction::ArmAngleSag;
    FusedAngleFeedback fb(fp, 0.005);
    FusedAngleFeedbackInput in;
    in.dt_s = 0.005;
    in.steady_walking = true;
    for (int k = 0; k < 400; ++k) {
        in.t_s = k * 0.005;
        in.gait_phase_rad = std::remainder(k * 0.005 * 2.0 * M_PI, 2.0 * M_PI);
        in.fused_pitch_rad = 0.1;  // a deviation the disabled K_a must ignore
        const auto& o = fb.update(in);
        EXPECT_EQ(o.actions[CorrectiveAction::ArmAngleSag], o.excitation_u);
        EXPECT_EQ(o.actions[CorrectiveAction::HipAngleSag], 0.0);
    }
    EXPECT_NE(fb.output().excitation_u, 0.0);
    EXPECT_NE(fb.output().pose_offsets.arm_angle_y_rad, 0.0);
}
