// DcmDeadband: the DCM residual through the smooth deadband of the fused-angle paper (eq. 11).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "stride/planning/dcm_deadband.hpp"

namespace sp = stride::planning;

TEST(DcmDeadband, SmallResidualsAreAnsweredLittleLargeOnesAllButTheRadius) {
    sp::DcmDeadbandParams p;
    p.enabled = true;
    p.radius_x_m = 0.01;
    p.radius_y_m = 0.03;
    const sp::DcmDeadband d(p);
    const double r[2] = {p.radius_x_m, p.radius_y_m};
    double prev[2] = {-1e9, -1e9};
    for (int i = -400; i <= 400; ++i) {
        const double x = 0.2 * i / 400.0;  // -0.2 .. 0.2 m on both axes
        const Eigen::Vector2d out = d.apply({x, x});
        for (int k = 0; k < 2; ++k) {
            SCOPED_TRACE("x = " + std::to_string(x) + ", axis " + std::to_string(k));
            // Odd, monotone, never more than the residual, and never more than r less.
            EXPECT_NEAR(d.apply({-x, -x})[k], -out[k], 1e-15);
            EXPECT_GE(out[k], prev[k] - 1e-15);
            prev[k] = out[k];
            EXPECT_LE(std::abs(out[k]), std::abs(x) + 1e-15);
            EXPECT_GE(std::abs(out[k]), std::abs(x) - r[k] - 1e-15);
            if (std::abs(x) >= 2 * r[k])
                EXPECT_NEAR(std::abs(out[k]), std::abs(x) - r[k], 1e-12);  // slope 1 beyond 2r
            else
                EXPECT_NEAR(std::abs(out[k]), x * x / (4 * r[k]), 1e-12);  // quadratic inside
        }
    }
}

TEST(DcmDeadband, DisabledOrZeroRadiusPassesTheResidualAndBadRadiiAreRefused) {
    sp::DcmDeadbandParams p;
    p.radius_x_m = p.radius_y_m = 0.05;
    const sp::DcmDeadband off(p);  // enabled = false by default
    p.enabled = true;
    p.radius_x_m = p.radius_y_m = 0.0;
    const sp::DcmDeadband zero(p);
    for (int i = -50; i <= 50; ++i) {
        const Eigen::Vector2d x(0.003 * i, -0.002 * i);
        EXPECT_EQ(off.apply(x), x);
        EXPECT_EQ(zero.apply(x), x);
    }
    for (double bad : {-1e-3, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
        p.radius_x_m = bad;
        EXPECT_THROW(sp::DcmDeadband{p}, std::invalid_argument);
        p.radius_x_m = 0.0;
        p.radius_y_m = bad;
        EXPECT_THROW(sp::DcmDeadband{p}, std::invalid_argument);
        p.radius_y_m = 0.0;
    }
}
