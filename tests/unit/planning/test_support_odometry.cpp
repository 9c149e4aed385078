// SupportOdometry: a synthetic turning walk (feet on a circle, CoM moving between them, trunk yaw
// turning) seen as the estimator reports it (CoM relative to the support foot in the trunk's
// yaw frame); the odometry recovers the feet and their midpoints.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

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
