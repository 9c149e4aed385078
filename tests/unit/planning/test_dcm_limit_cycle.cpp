// DcmLimitCycle: learned per-phase DCM deviation, per stance foot; the LIPM nominal DCM.
#include <gtest/gtest.h>

#include <cmath>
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
