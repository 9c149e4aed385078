#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stride/gait/feedback_timing.hpp"
#include "stride/math/smooth.hpp"

using namespace stride::gait;

namespace {
TimingFeedbackParams plain() {
    TimingFeedbackParams p;
    p.mean_filter_s = 0.0;  // one sample: no filter lag in these checks
    return p;
}
}  // namespace

TEST(TimingFeedback, Eq15Weight) {
    const TimingFeedbackParams p = plain();
    for (double mu = -std::numbers::pi; mu <= std::numbers::pi; mu += 0.05) {
        const auto o = TimingFeedback::evaluate(p, 0.1, mu, 2.4);
        const double w = stride::math::coerce(-1.4 * std::sin(mu - 0.3), -1.0, 1.0);
        EXPECT_DOUBLE_EQ(o.weight, w);
        EXPECT_DOUBLE_EQ(o.weighted_deviation_rad, 0.1 * w);
        EXPECT_DOUBLE_EQ(o.e_tx_rad, stride::math::smoothDeadband(0.1 * w, 0.02));
    }
    // Middle of the double support phases: no timing action.
    EXPECT_NEAR(TimingFeedback::evaluate(p, 0.2, 0.3, 2.4).frequency_delta_steps_s, 0.0, 1e-12);
    EXPECT_NEAR(
        TimingFeedback::evaluate(p, 0.2, 0.3 + std::numbers::pi, 2.4).frequency_delta_steps_s, 0.0,
        1e-12);
}

TEST(TimingFeedback, SpeedsUpWhenFallingTowardsTheSwingLeg) {
    // Right support (mu = pi/2), leaning left (d_phi < 0): weight -1, e > 0, speed up by K_su.
    const TimingFeedbackParams p = plain();
    const auto o = TimingFeedback::evaluate(p, -0.1, std::numbers::pi / 2, 2.4);
    EXPECT_DOUBLE_EQ(o.weight, -1.0);
    EXPECT_GT(o.e_tx_rad, 0.0);
    EXPECT_NEAR(o.frequency_delta_steps_s, 5.0 * (0.1 - 0.02), 1e-12);
    // Left support (mu = -pi/2), leaning right: also towards the swing leg.
    const auto l = TimingFeedback::evaluate(p, 0.1, -std::numbers::pi / 2, 2.4);
    EXPECT_NEAR(l.frequency_delta_steps_s, 5.0 * 0.08, 1e-12);
}

TEST(TimingFeedback, SlowsDownWhenPushedOverTheSupportFoot) {
    const TimingFeedbackParams p = plain();
    const auto o = TimingFeedback::evaluate(p, 0.1, std::numbers::pi / 2,
                                            2.4);  // right support, leaning right
    EXPECT_LT(o.e_tx_rad, 0.0);
    EXPECT_NEAR(o.frequency_delta_steps_s, -10.3 * 0.08, 1e-12);
    const auto l = TimingFeedback::evaluate(p, -0.1, -std::numbers::pi / 2, 2.4);
    EXPECT_NEAR(l.frequency_delta_steps_s, -10.3 * 0.08, 1e-12);
}

TEST(TimingFeedback, DeadbandAndFrequencyLimits) {
    const TimingFeedbackParams p = plain();
    // Inside the deadband: only the quadratic remainder.
    const auto s = TimingFeedback::evaluate(p, -0.01, std::numbers::pi / 2, 2.4);
    EXPECT_NEAR(s.frequency_delta_steps_s, 5.0 * 0.01 * 0.01 / (4 * 0.02), 1e-12);
    // Large push towards the swing leg: limited to f_max.
    const auto hi = TimingFeedback::evaluate(p, -1.0, std::numbers::pi / 2, 2.4);
    EXPECT_DOUBLE_EQ(hi.frequency_steps_s, 3.2);
    EXPECT_NEAR(hi.frequency_delta_steps_s, 0.8, 1e-12);
    // Large push over the support foot: the gait phase halts (f = 0), never negative.
    const auto lo = TimingFeedback::evaluate(p, 1.0, std::numbers::pi / 2, 2.4);
    EXPECT_DOUBLE_EQ(lo.frequency_steps_s, 0.0);
    EXPECT_NEAR(lo.frequency_delta_steps_s, -2.4, 1e-12);
    TimingFeedbackParams q = plain();
    q.min_frequency_steps_s = 0.5;
    EXPECT_DOUBLE_EQ(TimingFeedback::evaluate(q, 1.0, std::numbers::pi / 2, 2.4).frequency_steps_s,
                     0.5);
}

TEST(TimingFeedback, DisabledIsNominal) {
    TimingFeedbackParams p = plain();
    p.enabled = false;
    TimingFeedback t(p, 0.005);
    for (double mu = -std::numbers::pi; mu <= std::numbers::pi; mu += 0.1) {
        const auto o = t.update(0.3, mu, 2.4);
        EXPECT_EQ(o.frequency_delta_steps_s, 0.0);
        EXPECT_EQ(o.frequency_steps_s, 2.4);
    }
}

TEST(TimingFeedback, UsesTheMeanFilteredDeviation) {
    TimingFeedbackParams p;  // default 0.1 s mean filter
    TimingFeedback t(p, 0.005);
    TimingFeedbackOutput o;
    for (int k = 0; k < 10; ++k) o = t.update(-0.2, std::numbers::pi / 2, 2.4);  // 10 of 20 samples
    const auto ref = TimingFeedback::evaluate(p, -0.2 * 10 / 10.0, std::numbers::pi / 2, 2.4);
    EXPECT_NEAR(o.frequency_steps_s, ref.frequency_steps_s, 1e-12);  // mean of samples so far
    t.reset();
    for (int k = 0; k < 20; ++k) t.update(0.0, std::numbers::pi / 2, 2.4);
    for (int k = 0; k < 10; ++k) o = t.update(-0.2, std::numbers::pi / 2, 2.4);
    EXPECT_NEAR(o.frequency_steps_s,
                TimingFeedback::evaluate(p, -0.1, std::numbers::pi / 2, 2.4).frequency_steps_s,
                1e-12);
}
