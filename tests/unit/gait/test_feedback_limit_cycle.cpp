#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "stride/gait/feedback_limit_cycle.hpp"

using namespace stride::gait;

TEST(LimitCycle, SineOfThePhase) {
    LimitCycleParams p;
    p.roll_offset_rad = 0.01;
    p.roll_magnitude_rad = 0.05;
    p.roll_phase_rad = -0.5;
    p.pitch_offset_rad = 0.02;
    p.pitch_magnitude_rad = 0.01;
    p.pitch_phase_rad = 0.3;
    const ExpectedLimitCycle lc(p);
    for (double mu = -std::numbers::pi; mu <= std::numbers::pi; mu += 0.1) {
        EXPECT_DOUBLE_EQ(lc.expectedRoll(mu), 0.01 + 0.05 * std::sin(mu + 0.5));
        EXPECT_DOUBLE_EQ(lc.expectedPitch(mu), 0.02 + 0.01 * std::sin(mu - 0.3));
        const FusedDeviation d = lc.deviation(0.1, -0.2, mu);
        EXPECT_DOUBLE_EQ(d.roll_rad, 0.1 - lc.expectedRoll(mu));
        EXPECT_DOUBLE_EQ(d.pitch_rad, -0.2 - lc.expectedPitch(mu));
    }
}

TEST(LimitCycle, DefaultRollSwaysOntoTheRightFootInTheFirstHalf) {
    // Phase convention: right support for mu in (0, pi), positive roll = leaning right.
    const ExpectedLimitCycle lc;
    EXPECT_GT(lc.expectedRoll(std::numbers::pi / 2), 0.0);
    EXPECT_LT(lc.expectedRoll(-std::numbers::pi / 2), 0.0);
    EXPECT_DOUBLE_EQ(lc.expectedPitch(1.0), 0.0);
}

TEST(LimitCycle, FitRecoversParameters) {
    std::mt19937 rng(2);
    std::normal_distribution<double> n(0.0, 0.003);
    std::vector<double> mu, a;
    for (int k = 0; k < 2000; ++k) {
        const double m = std::remainder(0.0121 * k, 2 * std::numbers::pi);
        mu.push_back(m);
        a.push_back(0.005 + 0.04 * std::sin(m - (-0.7)) + n(rng));
    }
    const SineFit f = fitLimitCycle(mu, a);
    EXPECT_NEAR(f.offset_rad, 0.005, 5e-4);
    EXPECT_NEAR(f.magnitude_rad, 0.04, 5e-4);
    EXPECT_NEAR(f.phase_rad, -0.7, 0.02);
    EXPECT_NEAR(f.rms_residual_rad, 0.003, 5e-4);
    EXPECT_THROW(fitLimitCycle({0.1, 0.1, 0.1}, {1, 2, 3}), std::runtime_error);
    EXPECT_THROW(fitLimitCycle({0.1}, {1}), std::invalid_argument);
}
