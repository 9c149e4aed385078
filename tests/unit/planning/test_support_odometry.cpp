// SupportOdometry: a synthetic turning walk (feet on a circle, CoM moving between them, trunk yaw
// turning) seen as the estimator reports it (CoM relative to the support foot in the trunk's
// yaw frame); the odometry recovers the feet and their midpoints.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "stride/planning/steering.hpp"
#include "stride/planning/support_odometry.hpp"

namespace sp = stride::planning;

TEST(SupportOdometry, RecoversFeetOfATurningWalk) {
    // Foot k at angle k·0.2 on circles of radius 1 ± 0.06 (left inner: turning left).
    auto foot = [](int k) {
        const double a = 0.2 * k, r = k % 2 == 0 ? 0.94 : 1.06;
        return Eigen::Vector2d(r * std::sin(a), 1.0 - r * std::cos(a));
    };
    sp::SupportOdometry odo;
    const Eigen::Vector2d com0 = 0.5 * (foot(0) + foot(-1));
    odo.reset(com0);
    const int per_step = 50;
    for (int k = 0; k < 20; ++k) {
        const Eigen::Vector2d support = foot(k);
        for (int i = 0; i < per_step; ++i) {
            const double s = static_cast<double>(i) / per_step;
            // CoM from the midpoint of the previous pair to that of the next.
            const Eigen::Vector2d com =
                (1 - s) * 0.5 * (foot(k - 1) + foot(k)) + s * 0.5 * (foot(k) + foot(k + 1));
            const double yaw = 0.2 * (k + s) + 0.05 * std::sin(6.28 * s);  // trunk wobbles
            sp::SupportOdometryInput in;
            in.yaw_rad = yaw;
            in.support = k % 2 == 0 ? stride::common::Side::kLeft : stride::common::Side::kRight;
            in.com_local_m = Eigen::Rotation2Dd(-yaw) * (com - support);
            const auto& o = odo.step(in);
            EXPECT_LT((o.support_world_m - support).norm(), 1e-9) << k << " " << i;
            EXPECT_LT((o.com_world_m - com).norm(), 1e-9);
            EXPECT_EQ(o.switched, k > 0 && i == 0);
            if (k > 0) {
                EXPECT_LT((o.feet_midpoint_m - 0.5 * (foot(k) + foot(k - 1))).norm(), 1e-9);
            }
        }
    }
    EXPECT_EQ(odo.output().switches, 19);
}

// q0 of eq. (39): the mean of the support foot's yaw now and the other foot's at its liftoff (not
// the trunk's); wrap-safe across ±π (feet at ±(π − 0.05) walk along π, not along 0).
TEST(SupportOdometry, WalkingDirectionIsTheMeanOfTheFeetYawsAtTheirLastSupport) {
    const double pi = std::acos(-1.0);
    sp::SupportOdometry odo;
    odo.reset();
    // Left foot stands at yaw a_k, the right at b_k; each foot's yaw drifts while it stands (the
    // estimate's yaw drift), so the liftoff value is its last sample's.
    const double left_yaw[3] = {pi - 0.05, pi - 0.02, 0.3};
    const double right_yaw[3] = {-pi + 0.05, -pi + 0.01, 0.1};
    for (int k = 0; k < 6; ++k) {
        const bool left = k % 2 == 0;
        const int pair = k / 2;
        for (int i = 0; i < 20; ++i) {
            sp::SupportOdometryInput in;
            in.support = left ? stride::common::Side::kLeft : stride::common::Side::kRight;
            in.yaw_rad = 0.4 * std::sin(0.3 * i);  // the trunk swings: not q0
            const double drift = 0.001 * i;
            in.support_foot_yaw_rad = (left ? left_yaw[pair] : right_yaw[pair]) + drift;
            const auto& o = odo.step(in);
            const double other = k == 0 ? left_yaw[0]  // both feet start parallel
                                 : left ? right_yaw[(k - 1) / 2] + 0.019
                                        : left_yaw[pair] + 0.019;
            const double expect = left ? sp::walkingDirection(in.support_foot_yaw_rad, other)
                                       : sp::walkingDirection(other, in.support_foot_yaw_rad);
            EXPECT_NEAR(o.walking_direction_rad, expect, 1e-12) << k << " " << i;
        }
    }
    // The last pair's mean: (0.3 + 0.019 + 0.1 + 0.019) / 2 (the right foot's last sample).
    EXPECT_NEAR(odo.output().walking_direction_rad, 0.219, 1e-12);
    // A pair across ±π: q0 near π, not near 0 (the arithmetic mean's answer).
    sp::SupportOdometry wrap;
    wrap.reset();
    wrap.step({0.0, stride::common::Side::kLeft, {0.0, 0.0}, pi - 0.05});
    const auto& w = wrap.step({0.0, stride::common::Side::kRight, {0.0, 0.0}, -pi + 0.03});
    EXPECT_NEAR(std::abs(w.walking_direction_rad), pi - 0.01, 1e-12);
}
