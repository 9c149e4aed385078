// DcmLimitCycle: learned per-phase DCM deviation, per stance foot; the LIPM nominal DCM;
// DcmStepModel: the gait's step-to-step DCM gain fitted per phase.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "stride/planning/dcm_limit_cycle.hpp"

namespace sp = stride::planning;

TEST(DcmLimitCycle, LearnsTheMeanDeviationPerPhaseAndFoot) {
    sp::DcmLimitCycleParams p;
    p.bins = 10;
    p.warmup_visits = 5;
    sp::DcmLimitCycle c(p);
    EXPECT_EQ(c.expected(stride::common::Side::kLeft, 0.3), Eigen::Vector2d::Zero());
    // A gait whose DCM is 4 cm behind and 3 cm outside the LIPM's over the left stance, the
    // mirror over the right, plus +-1 cm alternating noise.
    for (int step = 0; step < 60; ++step) {
        const double noise = (step % 2 ? 0.01 : -0.01);
        for (int k = 0; k < 10; ++k) {
            const double s = (k + 0.5) / 10;
            c.learn(stride::common::Side::kLeft, s, Eigen::Vector2d(-0.04 * s + noise, 0.03));
            c.learn(stride::common::Side::kRight, s, Eigen::Vector2d(-0.04 * s + noise, -0.03));
        }
    }
    const auto l = c.expected(stride::common::Side::kLeft, 0.75),
               r = c.expected(stride::common::Side::kRight, 0.75);
    EXPECT_NEAR(l.x(), -0.04 * 0.75, 0.006);
    EXPECT_NEAR(l.y(), 0.03, 1e-9);
    EXPECT_NEAR(r.y(), -0.03, 1e-9);
    // A push-sized sample is not learned.
    c.learn(stride::common::Side::kLeft, 0.75, Eigen::Vector2d(0.5, 0.0));
    EXPECT_NEAR(c.expected(stride::common::Side::kLeft, 0.75).x(), l.x(), 1e-12);
}

TEST(DcmLimitCycle, WarmsUpAndCanBeDisabled) {
    sp::DcmLimitCycleParams p;
    p.bins = 4;
    p.warmup_visits = 4;
    sp::DcmLimitCycle c(p);
    c.learn(stride::common::Side::kRight, 0.1, Eigen::Vector2d(0.02, 0.0));
    EXPECT_NEAR(c.expected(stride::common::Side::kRight, 0.1).x(), 0.005, 1e-12);  // 1 of 4 visits
    EXPECT_EQ(c.expected(stride::common::Side::kRight, 0.6), Eigen::Vector2d::Zero());  // other bin
    p.enabled = false;
    sp::DcmLimitCycle off(p);
    off.learn(stride::common::Side::kRight, 0.1, Eigen::Vector2d(0.02, 0.0));
    EXPECT_EQ(off.expected(stride::common::Side::kRight, 0.1), Eigen::Vector2d::Zero());
    p.bins = 0;
    EXPECT_THROW(sp::DcmLimitCycle{p}, std::invalid_argument);
}

TEST(DcmLimitCycle, NominalDcmFollowsTheLipm) {
    sp::NominalStep n;
    n.duration_s = 0.5;
    n.landing_m = Eigen::Vector2d(0.05, -0.15);
    n.dcm_offset_m = Eigen::Vector2d(0.01, 0.02);
    const double w = 4.67;
    const auto at_T = sp::nominalDcm(n, w, 0.5);
    EXPECT_NEAR(at_T.x(), 0.06, 1e-12);
    EXPECT_NEAR(at_T.y(), -0.13, 1e-12);
    // xi' = omega0 (xi - u0) with u0 = 0 (eq. 2).
    const double h = 1e-6;
    const auto d = (sp::nominalDcm(n, w, 0.2 + h) - sp::nominalDcm(n, w, 0.2 - h)) / (2 * h);
    EXPECT_NEAR((d - w * sp::nominalDcm(n, w, 0.2)).norm(), 0.0, 1e-7);
}

namespace {
// Synthetic walking: a gait whose deviation d from its limit cycle grows as e^{w s T} over the
// step (w per axis, not the LIPM's), plus independent process noise, sampled at the centres of
// `bins` phase bins; d(T) at s = 1. The least-squares gain of bin k is then e^{w T (1 - s_k)}.
void walkSynthetic(sp::DcmStepModel& m, const Eigen::Vector2d& w, double T, int steps,
                   unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> start(0.0, 0.02), noise(0.0, 0.003);
    const int bins = m.params().bins;
    const double ds = 1.0 / bins;
    for (int k = 0; k < steps; ++k) {
        Eigen::Vector2d d(start(rng), start(rng));
        double s = 0.5 * ds;
        d = d.cwiseProduct((w * T * s).array().exp().matrix());
        for (int b = 0; b < bins; ++b) {
            m.record(s, d);
            const double next = std::min(1.0, s + ds);
            d = d.cwiseProduct((w * T * (next - s)).array().exp().matrix()) +
                Eigen::Vector2d(noise(rng), noise(rng));
            s = next;
        }
        m.endStep(d);
    }
}
}  // namespace

TEST(DcmStepModel, FitRecoversAKnownStepToStepGainPerPhase) {
    sp::DcmStepModelParams p;
    p.bins = 10;
    p.forgetting = 1e-4;      // ~ a plain least-squares fit over the 4000 steps
    p.max_deviation_m = 1.0;  // the synthetic deviations grow to ~0.2 m now and then
    p.warmup_steps = 10;
    sp::DcmStepModel m(p);
    const Eigen::Vector2d w(2.0, 3.0);  // the gait's effective omega per axis (LIPM: 4.67)
    const double T = 0.5, omega0 = 4.67;
    EXPECT_EQ(m.ratio(0.3, std::exp(omega0 * T * 0.7)), Eigen::Vector2d::Ones());  // no data
    walkSynthetic(m, w, T, 4000, 7);
    EXPECT_EQ(m.steps(), 4000);
    for (int b = 0; b < p.bins; ++b) {
        const double s = (b + 0.5) / p.bins;
        const Eigen::Vector2d g = m.gain(s);
        for (int k = 0; k < 2; ++k) {
            const double truth = std::exp(w[k] * T * (1.0 - s));
            EXPECT_NEAR(g[k] / truth, 1.0, 0.05) << "bin " << b << " axis " << k;
            // The planner's factor: the gait's gain over the LIPM's.
            const double lipm = std::exp(omega0 * T * (1.0 - s));
            EXPECT_NEAR(m.ratio(s, lipm)[k], std::clamp(g[k] / lipm, 0.0, 1.5), 1e-12);
        }
    }
    // A LIPM-like gait (w = omega0) is fitted as such: ratio 1 within the fit's accuracy.
    sp::DcmStepModel lipm_like(p);
    walkSynthetic(lipm_like, Eigen::Vector2d::Constant(omega0), T, 4000, 11);
    EXPECT_NEAR(lipm_like.ratio(0.25, std::exp(omega0 * T * 0.75)).x(), 1.0, 0.08);
}

TEST(DcmStepModel, WarmsUpIgnoresFallsAndUnexcitedBinsAndCanBeDisabled) {
    sp::DcmStepModelParams p;
    p.bins = 4;
    p.warmup_steps = 8;
    sp::DcmStepModel m(p);
    // A gait that damps every deviation to half by the touchdown: fitted gain 0.5.
    for (int k = 0; k < 4; ++k) {
        const double d = k % 2 ? 0.02 : -0.03;
        for (double s : {0.1, 0.35, 0.6, 0.85}) m.record(s, Eigen::Vector2d(d, -d));
        m.endStep(Eigen::Vector2d(0.5 * d, -0.5 * d));
    }
    EXPECT_NEAR(m.gain(0.1).x(), 0.5, 1e-12);
    EXPECT_NEAR(m.gain(0.9).y(), 0.5, 1e-12);
    // 4 of 8 warm-up steps: half-way from the LIPM (1) to 0.5 / 2.
    EXPECT_NEAR(m.ratio(0.1, 2.0).x(), 1.0 + 0.5 * (0.25 - 1.0), 1e-12);
    // A step with a fall-sized sample is not fitted.
    m.record(0.1, Eigen::Vector2d(0.5, 0.0));
    m.endStep(Eigen::Vector2d(0.01, 0.0));
    EXPECT_EQ(m.steps(), 4);
    EXPECT_NEAR(m.gain(0.1).x(), 0.5, 1e-12);
    // Standing still (deviations below min_excitation_m): not identified, the LIPM's gain.
    sp::DcmStepModel quiet(p);
    for (int k = 0; k < 20; ++k) {
        quiet.record(0.5, Eigen::Vector2d(0.001, 0.001));
        quiet.endStep(Eigen::Vector2d(0.0005, 0.0005));
    }
    EXPECT_TRUE(std::isnan(quiet.gain(0.5).x()));
    EXPECT_EQ(quiet.ratio(0.5, 3.0), Eigen::Vector2d::Ones());
    p.enabled = false;
    sp::DcmStepModel off(p);
    off.record(0.1, Eigen::Vector2d(0.02, 0.02));
    off.endStep(Eigen::Vector2d(0.01, 0.01));
    EXPECT_EQ(off.ratio(0.1, 2.0), Eigen::Vector2d::Ones());
    p.enabled = true;
    p.max_gain_ratio = -1.0;
    EXPECT_THROW(sp::DcmStepModel{p}, std::invalid_argument);
}

TEST(DcmStepModel, AbsorptionLimitPlansTheExcessOfAPushAtTheLipmsGain) {
    sp::DcmStepModelParams p;
    const sp::DcmStepModel unlimited(p);
    p.absorption_limit_enabled = true;
    p.max_absorbed_x_m = 0.02;
    p.max_absorbed_y_m = 0.04;
    const sp::DcmStepModel limited(p);
    const double limit[2] = {p.max_absorbed_x_m, p.max_absorbed_y_m};
    for (double ratio : {0.0, 0.3, 1.0, 1.4})
        for (int i = -30; i <= 30; ++i) {
            const Eigen::Vector2d d(0.005 * i, -0.004 * i);  // up to 0.15 / 0.12 m
            const Eigen::Vector2d r = Eigen::Vector2d::Constant(ratio);
            const Eigen::Vector2d a = limited.absorbed(d, r), u = unlimited.absorbed(d, r);
            for (int k = 0; k < 2; ++k) {
                SCOPED_TRACE("ratio " + std::to_string(ratio) + ", d " + std::to_string(d[k]));
                // Without the limit the planner plans on ratio x d; with it, on ratio x d within
                // the limit and on all of the excess beyond it.
                EXPECT_NEAR(d[k] - u[k], ratio * d[k], 1e-15);
                const double within = std::clamp(d[k], -limit[k], limit[k]);
                EXPECT_NEAR(d[k] - a[k], ratio * within + (d[k] - within), 1e-15);
                EXPECT_LE(std::abs(a[k]),
                          (1.0 - ratio < 0 ? ratio - 1.0 : 1.0 - ratio) * limit[k] + 1e-15);
            }
        }
    p.max_absorbed_y_m = -0.01;
    EXPECT_THROW(sp::DcmStepModel{p}, std::invalid_argument);
}
