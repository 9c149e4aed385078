#include <gtest/gtest.h>

#include <cmath>

#include "stride/gait/feedback_actions.hpp"
#include "stride/gait/feedback_integral.hpp"

using namespace stride::gait;

TEST(IntegralFeedback, ConvergesToHalfLifeScaledDeviation) {
    IntegralFeedbackParams p;
    p.gain_sag = 2.0;
    IntegralFeedback f(p, 0.005);
    AxisPair e;
    for (int k = 0; k < 120 * 200; ++k) e = f.update({-0.01, 0.02}, 0.005);  // 24 half-lives
    const double a = std::pow(0.5, 0.005 / 5.0);
    EXPECT_NEAR(f.integrals().sag, 0.02 * 0.005 / (1 - a), 1e-6);
    EXPECT_NEAR(e.sag, 2.0 * f.integrals().sag, 1e-12);
    EXPECT_NEAR(e.lat, f.integrals().lat, 1e-12);
    EXPECT_LT(e.lat, 0.0);
}

TEST(IntegralFeedback, IndependentOfControlRate) {
    IntegralFeedback slow({}, 0.01), fast({}, 0.005);
    for (int k = 0; k < 300; ++k) slow.update({0.0, 0.03}, 0.01);
    for (int k = 0; k < 600; ++k) fast.update({0.0, 0.03}, 0.005);
    EXPECT_NEAR(slow.output().sag, fast.output().sag, 1e-3 * fast.output().sag);
}

TEST(IntegralFeedback, FreezeThenDecayWhenUnused) {
    IntegralFeedbackParams p;
    p.freeze_after_s = 0.1;
    p.decay_after_s = 1.0;
    p.half_life_s = 0.5;
    IntegralFeedback f(p, 0.01);
    for (int k = 0; k < 100; ++k) f.update({0.0, 0.05}, 0.01);
    const double learnt = f.integrals().sag;
    // Unused: integrates for 0.1 s more, then holds.
    for (int k = 0; k < 10; ++k) f.update({0.0, 0.05}, 0.01, false);
    const double held = f.integrals().sag;
    EXPECT_GT(held, learnt);
    for (int k = 0; k < 80; ++k) f.update({0.0, 0.5}, 0.01, false);
    EXPECT_DOUBLE_EQ(f.integrals().sag, held);
    // After decay_after_s unused, it decays with the half-life regardless of the input.
    for (int k = 0; k < 10; ++k) f.update({0.0, 0.5}, 0.01, false);
    for (int k = 0; k < 50; ++k) f.update({0.0, 0.5}, 0.01, false);
    EXPECT_LT(f.integrals().sag, 0.6 * held);
    // Used again: integrates again.
    const double before = f.integrals().sag;
    f.update({0.0, 0.5}, 0.01, true);
    EXPECT_GT(f.integrals().sag, before);
}

TEST(IntegralFeedback, SustainedForwardLeanShiftsTheCoMBack) {
    IntegralFeedback f({}, 0.005);
    FusedFeedbackVector v;
    for (int k = 0; k < 1000; ++k) v.i = f.update({0.02, 0.02}, 0.005);
    const CorrectivePoseOffsets o = toPoseOffsets(CorrectiveActionMixer().compute(v));
    EXPECT_GT(o.foot_pos_x_m, 0.0);  // feet forward = CoM backwards relative to the feet
    EXPECT_LT(o.foot_pos_y_m, 0.0);  // leaning right: feet to the right = CoM to the left
}

TEST(IntegralFeedback, DisabledIsExactlyZeroAndResetWorks) {
    IntegralFeedbackParams p;
    p.enabled = false;
    IntegralFeedback f(p, 0.005);
    for (int k = 0; k < 100; ++k) {
        const AxisPair e = f.update({0.1, 0.1}, 0.005);
        EXPECT_EQ(e.lat, 0.0);
        EXPECT_EQ(e.sag, 0.0);
    }
    IntegralFeedback g({}, 0.005);
    for (int k = 0; k < 100; ++k) g.update({0.1, 0.1}, 0.005);
    g.resetIntegrals({0.5, -0.5});
    EXPECT_DOUBLE_EQ(g.integrals().lat, 0.5);
    EXPECT_DOUBLE_EQ(g.integrals().sag, -0.5);
}
