#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stride/math/filters.hpp"
#include "stride/math/smooth.hpp"

using namespace stride::math;

// ------------------------------------------------------------------------------ smooth shaping

namespace {
// Central difference slope, for C1 checks.
template <class F>
double slopeAt(F f, double x, double h = 1e-7) {
    return (f(x + h) - f(x - h)) / (2.0 * h);
}
}  // namespace

TEST(SmoothDeadband, MatchesEq11AndIsOdd) {
    const double r = 0.05;
    EXPECT_DOUBLE_EQ(smoothDeadband(0.0, r), 0.0);
    EXPECT_DOUBLE_EQ(smoothDeadband(0.04, r), 0.04 * 0.04 / (4 * r));
    EXPECT_DOUBLE_EQ(smoothDeadband(-0.04, r), -0.04 * 0.04 / (4 * r));
    EXPECT_DOUBLE_EQ(smoothDeadband(0.3, r), 0.25);
    EXPECT_DOUBLE_EQ(smoothDeadband(-0.3, r), -0.25);
    for (double x = -0.5; x <= 0.5; x += 0.0137)
        EXPECT_DOUBLE_EQ(smoothDeadband(x, r), -smoothDeadband(-x, r));
    // r = 0: identity.
    EXPECT_DOUBLE_EQ(smoothDeadband(0.123, 0.0), 0.123);
}

TEST(SmoothDeadband, IsC1AtTheJoin) {
    const double r = 0.05;
    auto f = [r](double x) { return smoothDeadband(x, r); };
    for (double x0 : {2 * r, -2 * r}) {
        const double eps = 1e-9;
        EXPECT_NEAR(f(x0 - eps), f(x0 + eps), 1e-8);
        EXPECT_NEAR(slopeAt(f, x0 - 1e-5, 1e-7), slopeAt(f, x0 + 1e-5, 1e-7), 1e-3);
        EXPECT_NEAR(slopeAt(f, x0), 1.0, 1e-5);
    }
    EXPECT_NEAR(slopeAt(f, 0.0), 0.0, 1e-6);
    // Monotone non-decreasing.
    double prev = f(-1.0);
    for (double x = -1.0; x <= 1.0; x += 1e-3) {
        EXPECT_GE(f(x), prev - 1e-15);
        prev = f(x);
    }
}

TEST(SharpDeadband, ZeroInsideShiftedOutside) {
    EXPECT_DOUBLE_EQ(sharpDeadband(0.05, 0.1), 0.0);
    EXPECT_DOUBLE_EQ(sharpDeadband(0.3, 0.1), 0.2);
    EXPECT_DOUBLE_EQ(sharpDeadband(-0.3, 0.1), -0.2);
}

TEST(SoftCoercion, LinearInTheMiddleAndNeverReachesLimits) {
    const double lo = -0.4, hi = 0.6, b = 0.1;
    for (double x = lo + b; x <= hi - b; x += 0.01) EXPECT_DOUBLE_EQ(coerceSoft(x, lo, hi, b), x);
    for (double x = -100.0; x <= 100.0; x += 0.37) {
        const double v = coerceSoft(x, lo, hi, b);
        EXPECT_GE(v, lo);
        EXPECT_LE(v, hi);
        if (std::fabs(x) < 2.0) {  // strictly inside until exp() underflows
            EXPECT_GT(v, lo);
            EXPECT_LT(v, hi);
        }
    }
    EXPECT_NEAR(coerceSoft(1e3, lo, hi, b), hi, 1e-12);
    EXPECT_NEAR(coerceSoft(-1e3, lo, hi, b), lo, 1e-12);
    // eq. (10) inside the buffer.
    EXPECT_DOUBLE_EQ(coerceSoft(0.58, lo, hi, b), hi - b * std::exp(-(0.58 - (hi - b)) / b));
}

TEST(SoftCoercion, IsC1AtBufferEdges) {
    const double lo = -0.4, hi = 0.6, b = 0.1;
    auto f = [&](double x) { return coerceSoft(x, lo, hi, b); };
    for (double x0 : {hi - b, lo + b}) {
        EXPECT_NEAR(f(x0 - 1e-9), f(x0 + 1e-9), 1e-8);
        EXPECT_NEAR(slopeAt(f, x0 - 1e-5), slopeAt(f, x0 + 1e-5), 1e-3);
        EXPECT_NEAR(slopeAt(f, x0 + 1e-5), 1.0, 1e-3);
    }
}

TEST(SoftCoercion, BufferClampedAndDegenerateCases) {
    // Buffer larger than half the range is clamped: still continuous and within range.
    EXPECT_NEAR(coerceSoft(0.5, 0.0, 1.0, 5.0), 1.0 - 0.5 * std::exp(0.0), 1e-15);
    EXPECT_DOUBLE_EQ(coerceSoft(2.0, 0.0, 1.0, 0.0), 1.0);  // b = 0: hard coercion
    EXPECT_DOUBLE_EQ(coerce(2.0, 0.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(coerce(-2.0, 0.0, 1.0), 0.0);
}

// -------------------------------------------------------------------------------- mean filter

TEST(MeanFilter, ConstantAndWindow) {
    MeanFilter f(4);
    EXPECT_DOUBLE_EQ(f.mean(), 0.0);
    EXPECT_DOUBLE_EQ(f.add(2.0), 2.0);
    EXPECT_DOUBLE_EQ(f.add(4.0), 3.0);
    f.add(6.0);
    f.add(8.0);
    EXPECT_DOUBLE_EQ(f.mean(), 5.0);
    EXPECT_TRUE(f.full());
    EXPECT_DOUBLE_EQ(f.add(10.0), 7.0);  // 4, 6, 8, 10
    EXPECT_DOUBLE_EQ(f.add(std::numeric_limits<double>::quiet_NaN()), 7.0);
    f.resize(2);
    EXPECT_DOUBLE_EQ(f.mean(), 9.0);  // most recent two kept
    f.reset();
    EXPECT_EQ(f.count(), 0u);
}

TEST(MeanFilter, NoDriftOverLongRuns) {
    MeanFilter f(7);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-1e3, 1e3);
    for (int i = 0; i < 200000; ++i) f.add(d(rng));
    for (int i = 0; i < 7; ++i) f.add(0.25);
    EXPECT_NEAR(f.mean(), 0.25, 1e-12);
}

TEST(SamplesForDuration, SecondsToSamples) {
    EXPECT_EQ(samplesForDuration(0.1, 0.005), 20u);
    EXPECT_EQ(samplesForDuration(0.1, 0.01), 10u);
    EXPECT_EQ(samplesForDuration(0.0, 0.005), 1u);
    EXPECT_THROW(samplesForDuration(0.1, 0.0), std::invalid_argument);
}

// ------------------------------------------------------------------------------------- WLBF

TEST(Wlbf, ExactOnLinesWithNonUniformTimeSteps) {
    WlbfFilter f(10);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> step(0.0001, 0.02), wd(0.1, 3.0);
    double t = 1000.0;  // large absolute time: fit must stay well conditioned
    for (int i = 0; i < 25; ++i) {
        t += step(rng);
        f.add(t, 0.3 - 2.5 * (t - 1000.0), wd(rng));
    }
    EXPECT_NEAR(f.slope(), -2.5, 1e-9);
    EXPECT_NEAR(f.value(), 0.3 - 2.5 * (t - 1000.0), 1e-10);
    EXPECT_NEAR(f.valueAt(t + 0.1), 0.3 - 2.5 * (t + 0.1 - 1000.0), 1e-9);
}

TEST(Wlbf, ConstantsAndDegenerateTimes) {
    WlbfFilter f(5);
    EXPECT_FALSE(f.fit().valid);
    f.add(0.0, 1.5);
    EXPECT_TRUE(f.fit().valid);
    EXPECT_DOUBLE_EQ(f.value(), 1.5);
    EXPECT_DOUBLE_EQ(f.slope(), 0.0);
    // Two samples at the same instant: weighted mean, no slope.
    f.add(0.0, 3.5, 3.0);
    EXPECT_DOUBLE_EQ(f.value(), (1.5 + 3 * 3.5) / 4.0);
    EXPECT_DOUBLE_EQ(f.slope(), 0.0);
    WlbfFilter g(4);
    for (int i = 0; i < 9; ++i) g.add(0.01 * i, -0.7);
    EXPECT_NEAR(g.value(), -0.7, 1e-14);
    EXPECT_NEAR(g.slope(), 0.0, 1e-10);
}

TEST(Wlbf, WeightsSelectSamples) {
    WlbfFilter f(6);
    // Zero-weight outliers have no influence.
    for (int i = 0; i < 6; ++i) {
        const double t = 0.01 * i;
        const bool outlier = (i == 2 || i == 4);
        f.add(t, outlier ? 100.0 : 2.0 * t, outlier ? 0.0 : 1.0);
    }
    EXPECT_NEAR(f.slope(), 2.0, 1e-10);
    EXPECT_NEAR(f.value(), 0.1, 1e-12);
    EXPECT_FALSE(f.add(0.1, std::numeric_limits<double>::infinity()));
}

TEST(Wlbf, KeepsOnlyTheLastNSamples) {
    WlbfFilter f(3);
    f.add(0.0, 50.0);
    f.add(0.1, -50.0);
    for (int i = 2; i < 5; ++i) f.add(0.1 * i, 1.0 + 0.1 * i);
    EXPECT_NEAR(f.slope(), 1.0, 1e-12);
    f.resize(2);
    EXPECT_NEAR(f.slope(), 1.0, 1e-12);
    EXPECT_EQ(f.count(), 2u);
}

TEST(Wlbf, SlopeOfNoisySineTracksDerivative) {
    // Sanity: smoothing a noisy signal still estimates its derivative (window << period).
    WlbfFilter f(35);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 0.002);
    const double dt = 0.005, w = 2.0;
    double t = 0.0;
    for (int i = 0; i < 400; ++i, t += dt) f.add(t, 0.1 * std::sin(w * t) + n(rng));
    const double tl = t - dt;
    // The fit over 0.17 s is centred ~0.085 s in the past; compare there.
    const double tc = tl - 0.5 * 34 * dt;
    EXPECT_NEAR(f.slope(), 0.1 * w * std::cos(w * tc), 0.02);
}

// ------------------------------------------------------------------------------- EW integrator

TEST(EwIntegrator, HalfLifeProperty) {
    for (double dt : {0.005, 0.01, 0.0371}) {
        EwIntegrator I(2.0);
        I.reset(1.0);
        double t = 0.0;
        while (t + dt <= 2.0 + 1e-12) {
            I.decay(dt);
            t += dt;
        }
        I.decay(2.0 - t);  // land exactly on T_h
        EXPECT_NEAR(I.value(), 0.5, 1e-12) << "dt " << dt;
    }
}

TEST(EwIntegrator, JitteringTimeStepsKeepTheHalfLife) {
    EwIntegrator I(1.0);
    I.reset(8.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(0.001, 0.02);
    double t = 0.0;
    while (t < 3.0) {
        const double dt = std::min(d(rng), 3.0 - t);
        I.decay(dt);
        t += dt;
    }
    EXPECT_NEAR(I.value(), 1.0, 1e-10);
}

TEST(EwIntegrator, DifferenceEquationAndSteadyState) {
    EwIntegrator I(5.0);
    const double dt = 0.005, a = std::pow(0.5, dt / 5.0);
    EXPECT_DOUBLE_EQ(I.alpha(dt), a);
    double ref = 0.0;
    for (int k = 0; k < 10; ++k) {
        const double x = 0.1 * k;
        ref = x * dt + a * ref;  // eq. (13) with the sample weighted by dt
        I.update(x, dt);
    }
    EXPECT_NEAR(I.value(), ref, 1e-15);
    // Constant input: I -> x dt / (1 - alpha), about x T_h / ln 2.
    I.reset();
    for (int k = 0; k < 40000; ++k) I.update(0.02, dt);
    EXPECT_NEAR(I.value(), 0.02 * dt / (1 - a), 1e-9);
    EXPECT_NEAR(I.value(), 0.02 * 5.0 / std::log(2.0), 2e-4);
}

TEST(EwIntegrator, LimitsAndBadInput) {
    EwIntegrator zero(0.0), classic(std::numeric_limits<double>::infinity());
    zero.update(1.0, 0.01);
    zero.update(3.0, 0.01);
    EXPECT_DOUBLE_EQ(zero.value(), 0.03);  // alpha = 0: last sample only
    for (int k = 0; k < 100; ++k) classic.update(1.0, 0.01);
    EXPECT_NEAR(classic.value(), 1.0, 1e-12);  // alpha = 1: plain integral
    classic.update(std::numeric_limits<double>::quiet_NaN(), 0.01);
    classic.update(1.0, -0.01);
    EXPECT_NEAR(classic.value(), 1.0, 1e-12);
}

// -------------------------------------------------------------------------------- rate limiter

TEST(RateLimiter, SlopeOnly) {
    RateLimiter r(
        {.max_rate_per_s = 0.4, .max_rate_change_per_s2 = 1e300, .decel_to_accel_ratio = 2.0});
    const double dt = 0.005;
    for (int k = 0; k < 100; ++k) r.update(1.0, dt);
    EXPECT_NEAR(r.value(), 0.2, 1e-12);
    for (int k = 0; k < 1000; ++k) r.update(1.0, dt);
    EXPECT_DOUBLE_EQ(r.value(), 1.0);
    // Towards zero the deceleration ratio applies.
    for (int k = 0; k < 100; ++k) r.update(0.0, dt);
    EXPECT_NEAR(r.value(), 0.6, 1e-12);
    EXPECT_DOUBLE_EQ(slopeLimit(0.0, 1.0, 2.0, 1.0, 0.1), 0.2);
    EXPECT_DOUBLE_EQ(slopeLimit(0.0, -1.0, 2.0, 1.0, 0.1), -0.1);
}

TEST(RateLimiter, RateAndJerkLimitedStepWithoutOvershoot) {
    const double vmax = 0.5, jmax = 2.0, dt = 0.005;
    RateLimiter r(
        {.max_rate_per_s = vmax, .max_rate_change_per_s2 = jmax, .decel_to_accel_ratio = 1.0});
    double prev_v = 0.0, maxx = 0.0;
    for (int k = 0; k < 2000; ++k) {
        r.update(1.0, dt);
        EXPECT_LE(std::fabs(r.rate()), vmax + 1e-12);
        EXPECT_LE(std::fabs(r.rate() - prev_v), jmax * dt + 1e-9);
        prev_v = r.rate();
        maxx = std::max(maxx, r.value());
    }
    EXPECT_NEAR(r.value(), 1.0, 1e-9);
    EXPECT_LE(maxx, 1.0 + 1e-9);
    EXPECT_DOUBLE_EQ(r.rate(), 0.0);
}
