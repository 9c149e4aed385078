#include <gtest/gtest.h>

#include "stride/gait/feedback_actions.hpp"
#include "stride/gait/feedback_derivative.hpp"
#include "stride/math/smooth.hpp"

using namespace stride::gait;

TEST(DerivativeFeedback, SlopeDeadbandGain) {
    DerivativeFeedbackParams p;
    p.deadband_lat_rad_s = 0.1;
    p.deadband_sag_rad_s = 0.05;
    p.gain_lat = 0.3;
    p.gain_sag = 0.7;
    DerivativeFeedback f(p, 0.005);
    AxisPair out;
    double t = 10.0;
    for (int k = 0; k < 100; ++k, t += 0.005) out = f.update({-0.4 * t, 0.25 * t}, t);
    EXPECT_NEAR(f.slopes().sag, 0.25, 1e-9);
    EXPECT_NEAR(f.slopes().lat, -0.4, 1e-9);
    EXPECT_NEAR(out.sag, 0.7 * stride::math::smoothDeadband(0.25, 0.05), 1e-9);
    EXPECT_NEAR(out.lat, 0.3 * stride::math::smoothDeadband(-0.4, 0.1), 1e-9);
}

TEST(DerivativeFeedback, NonUniformTimestamps) {
    DerivativeFeedbackParams p;
    p.deadband_sag_rad_s = 0.0;
    p.gain_sag = 1.0;
    DerivativeFeedback f(p, 0.005);
    double t = 0.0;
    AxisPair out;
    for (int k = 0; k < 100; ++k) {
        t += (k % 3 == 0) ? 0.001 : 0.007;
        out = f.update({0.0, 0.5 * t + 0.1}, t);
    }
    EXPECT_NEAR(out.sag, 0.5, 1e-9);
}

TEST(DerivativeFeedback, ForwardPitchingVelocityGivesArmsBackward) {
    DerivativeFeedback f({}, 0.005);
    AxisPair e;
    double t = 0.0;
    for (int k = 0; k < 100; ++k, t += 0.005) e = f.update({0.0, 0.5 * t}, t);  // 0.5 rad/s
    EXPECT_GT(e.sag, 0.0);
    FusedFeedbackVector v;
    v.d = e;
    EXPECT_GT(toPoseOffsets(CorrectiveActionMixer().compute(v)).arm_angle_y_rad, 0.0);
}

TEST(DerivativeFeedback, DisabledIsExactlyZero) {
    DerivativeFeedbackParams p;
    p.enabled = false;
    DerivativeFeedback f(p, 0.005);
    double t = 0.0;
    for (int k = 0; k < 100; ++k, t += 0.005) {
        const AxisPair out = f.update({3.0 * t, -2.0 * t}, t);
        EXPECT_EQ(out.lat, 0.0);
        EXPECT_EQ(out.sag, 0.0);
    }
}
