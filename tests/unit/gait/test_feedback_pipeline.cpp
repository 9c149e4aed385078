#include <gtest/gtest.h>

#include <numbers>

#include "stride/gait/feedback_pipeline.hpp"

using namespace stride::gait;

TEST(FusedAngleFeedbackPipeline, ForwardLeanWhileWalking) {
    FusedAngleFeedbackParams p;
    FusedAngleFeedback fb(p, 0.005);
    FusedAngleFeedbackInput in;
    in.dt_s = 0.005;
    in.nominal_frequency_steps_s = 2.4;
    in.gcv_x = 1.0;
    double mu = 0.0;
    for (int k = 0; k < 400; ++k) {
        in.t_s = 0.005 * k;
        in.gait_phase_rad = mu;
        in.fused_roll_rad = ExpectedLimitCycle(p.limit_cycle).expectedRoll(mu);  // on the cycle
        in.fused_pitch_rad = 0.12;
        fb.update(in);
        mu = std::remainder(mu + std::numbers::pi * 2.4 * 0.005, 2 * std::numbers::pi);
    }
    const auto& o = fb.output();
    EXPECT_NEAR(o.deviation.roll_rad, 0.0, 1e-15);
    EXPECT_GT(o.e.p.sag, 0.0);
    EXPECT_GT(o.e.i.sag, 0.0);
    EXPECT_GT(o.pose_offsets.arm_angle_y_rad, 0.0);
    EXPECT_GT(o.pose_offsets.foot_pos_x_m, 0.0);
    EXPECT_GT(o.virtual_slope.height_gradient_m, 0.0);
    EXPECT_NEAR(o.timing.frequency_delta_steps_s, 0.0, 1e-12);
    EXPECT_TRUE(o.support_fade_left == 0.0 || o.support_fade_right == 0.0);
}

TEST(FusedAngleFeedbackPipeline, EverythingDisabledIsExactlyZero) {
    FusedAngleFeedbackParams p;
    p.proportional.enabled = p.derivative.enabled = p.integral.enabled = false;
    p.timing.enabled = p.virtual_slope.enabled = false;
    FusedAngleFeedback fb(p, 0.005);
    FusedAngleFeedbackInput in;
    in.dt_s = 0.005;
    in.nominal_frequency_steps_s = 2.0;
    in.gcv_x = 1.0;
    for (int k = 0; k < 100; ++k) {
        in.t_s = 0.005 * k;
        in.gait_phase_rad = 0.03 * k;
        in.fused_roll_rad = 0.2;
        in.fused_pitch_rad = -0.3 + 0.01 * k;
        const auto& o = fb.update(in);
        for (double u : o.actions.u) EXPECT_EQ(u, 0.0);
        EXPECT_EQ(o.timing.frequency_delta_steps_s, 0.0);
        EXPECT_EQ(o.virtual_slope.height_gradient_m, 0.0);
    }
}

// The gait's commanded lean is part of the expected pitch: leaning exactly as commanded is no
// deviation (nothing for the integrator to wind up on), and the flag restores the paper's form.
TEST(FusedAngleFeedbackPipeline, CommandedGaitLeanIsExpected) {
    for (const bool include : {true, false}) {
        FusedAngleFeedbackParams p;
        p.limit_cycle.include_gait_lean = include;
        FusedAngleFeedback fb(p, 0.005);
        FusedAngleFeedbackInput in;
        in.dt_s = 0.005;
        in.nominal_frequency_steps_s = 2.0;
        in.gcv_x = 0.75;
        in.gait_lean_pitch_rad = 0.03;
        for (int k = 0; k < 400; ++k) {
            in.t_s = 0.005 * k;
            in.gait_phase_rad =
                std::remainder(k * 0.005 * std::numbers::pi * 2.0, 2 * std::numbers::pi);
            in.fused_roll_rad = ExpectedLimitCycle(p.limit_cycle).expectedRoll(in.gait_phase_rad);
            in.fused_pitch_rad =
                ExpectedLimitCycle(p.limit_cycle).expectedPitch(in.gait_phase_rad) + 0.03;
            fb.update(in);
        }
        const auto& o = fb.output();
        if (include) {
            EXPECT_NEAR(o.deviation.pitch_rad, 0.0, 1e-15);
            EXPECT_EQ(o.e.i.sag, 0.0);
        } else {
            EXPECT_NEAR(o.deviation.pitch_rad, 0.03, 1e-15);
            EXPECT_GT(o.e.i.sag, 0.0);
        }
    }
}
