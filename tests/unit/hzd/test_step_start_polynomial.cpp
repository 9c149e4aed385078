// u_c / ξ_xyc of eq. (26)–(27), steering paper: initial value and slope, zero past mid-step, C².
#include <gtest/gtest.h>

#include "stride/hzd/step_start_polynomial.hpp"

namespace stride::hzd {
namespace {

TEST(StepStartPolynomial, MeetsEquation27AndVanishesPastMidStep) {
    for (double theta_i : {-0.25, -0.3}) {
        const double theta_f = 0.25, theta_m = 0.5 * (theta_i + 0.25), rate = 0.8;
        (void)theta_f;
        Eigen::VectorXd y(3), yd(3);
        y << 0.01, -0.02, 0.0;
        yd << 0.01, 0.3, -0.5;
        StepStartPolynomial p(3);
        p.reset(y, yd, theta_i, rate, theta_m);
        Eigen::VectorXd v, d1, d2;
        p.evaluate(theta_i, v, d1, d2);
        EXPECT_NEAR((v - y).norm(), 0.0, 1e-14);           // u_c(θ_i) = y_3i
        EXPECT_NEAR((d1 - yd / rate).norm(), 0.0, 1e-12);  // ∂u_c/∂θ(θ_i) = ẏ_3i/θ̇_i
        // Identically zero from the middle of the step on (third line of eq. 27).
        for (double th = theta_m; th < 0.6; th += 0.01) {
            p.evaluate(th, v, d1, d2);
            EXPECT_EQ(v.norm() + d1.norm() + d2.norm(), 0.0) << th;
        }
        // C² join at θ_m (footnote 1): value, slope and curvature tend to zero from below.
        p.evaluate(theta_m - 1e-4, v, d1, d2);
        EXPECT_LT(v.norm(), 1e-8);
        EXPECT_LT(d1.norm(), 1e-5);
        EXPECT_LT(d2.norm(), 0.1);
        // The θ derivatives are those of the value (central differences).
        const double th = 0.5 * (theta_i + theta_m), h = 1e-6;
        Eigen::VectorXd vp, vm, t1, t2;
        p.evaluate(th + h, vp, t1, t2);
        p.evaluate(th - h, vm, t1, t2);
        p.evaluate(th, v, d1, d2);
        EXPECT_NEAR(((vp - vm) / (2 * h) - d1).norm(), 0.0, 1e-7);
        Eigen::VectorXd d1p, d1m;
        p.evaluate(th + h, vp, d1p, t2);
        p.evaluate(th - h, vm, d1m, t2);
        EXPECT_NEAR(((d1p - d1m) / (2 * h) - d2).norm(), 0.0, 1e-5);
    }
}

TEST(StepStartPolynomial, DegenerateStartGivesNoCorrection) {
    StepStartPolynomial p(2);
    Eigen::VectorXd v, d1, d2;
    p.reset(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(1, 1), 0.1, 0.0, 0.3);  // θ̇ = 0
    EXPECT_FALSE(p.active());
    p.reset(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(1, 1), 0.3, 1.0, 0.3);  // already mid-step
    EXPECT_FALSE(p.active());
    p.evaluate(0.1, v, d1, d2);
    EXPECT_EQ(v.norm(), 0.0);
}

}  // namespace
}  // namespace stride::hzd
