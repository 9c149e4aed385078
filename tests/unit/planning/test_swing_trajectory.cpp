// Swing trajectories, §III: boundary conditions of eq. (15)–(17), 0 ≤ Z ≤ Z_max, regeneration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/planning/swing_trajectory.hpp"

namespace sp = stride::planning;

TEST(Quintic, HitsBoundaryConditions) {
    const auto q = sp::QuinticSegment::fromBoundary(0.1, 0.3, -0.5, 2.0, 0.45, 1.2, 0.4, -1.0);
    EXPECT_NEAR(q.position(0.1), 0.3, 1e-12);
    EXPECT_NEAR(q.velocity(0.1), -0.5, 1e-12);
    EXPECT_NEAR(q.acceleration(0.1), 2.0, 1e-10);
    EXPECT_NEAR(q.position(0.45), 1.2, 1e-12);
    EXPECT_NEAR(q.velocity(0.45), 0.4, 1e-10);
    EXPECT_NEAR(q.acceleration(0.45), -1.0, 1e-8);
    // Derivatives consistent with the position (finite differences).
    const double h = 1e-6, t = 0.27;
    EXPECT_NEAR(q.velocity(t), (q.position(t + h) - q.position(t - h)) / (2 * h), 1e-6);
    EXPECT_NEAR(q.acceleration(t), (q.velocity(t + h) - q.velocity(t - h)) / (2 * h), 1e-5);
}

TEST(VerticalSwing, FromRestReachesApexAndStaysInBounds) {
    sp::SwingParams p;
    sp::VerticalSwingQp v(p);
    const double T = 0.35;
    ASSERT_EQ(v.solve(0.0, 0.0, 0.0, 0.0, T), sp::SwingHeightStatus::kOptimal);
    EXPECT_NEAR(v.position(0.0), 0.0, 1e-12);
    EXPECT_NEAR(v.velocity(0.0), 0.0, 1e-10);
    EXPECT_NEAR(v.acceleration(0.0), 0.0, 1e-8);
    EXPECT_NEAR(v.position(T), 0.0, 1e-12);
    EXPECT_NEAR(v.velocity(T), 0.0, 1e-10);
    EXPECT_NEAR(v.acceleration(T), 0.0, 1e-8);
    EXPECT_NEAR(v.position(T / 2), p.apex_height_m, 2e-3);
    for (int i = 0; i <= 1000; ++i) {
        const double z = v.position(T * i / 1000.0);
        EXPECT_GE(z, -1e-6);
        EXPECT_LE(z, p.max_height_m + 1e-6);
    }
}

TEST(VerticalSwing, ApexAboveMaxIsClipped) {
    sp::SwingParams p;
    p.apex_height_m = 0.3;  // wanted higher than allowed
    p.max_height_m = 0.12;
    sp::VerticalSwingQp v(p);
    ASSERT_EQ(v.solve(0.0, 0.0, 0.0, 0.0, 0.5), sp::SwingHeightStatus::kOptimal);
    double zmax = 0;
    for (int i = 0; i <= 2000; ++i) zmax = std::max(zmax, v.position(0.5 * i / 2000.0));
    EXPECT_LE(zmax, p.max_height_m + 1e-6);
    EXPECT_GT(zmax, p.max_height_m - 0.01);
}

// Regenerated every cycle with a landing time and point that change (as under a push): the
// desired state is continuous, the boundary conditions hold, the height stays within bounds.
TEST(SwingTrajectory, RegenerationKeepsContinuityAndBounds) {
    sp::SwingParams p;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int statuses[4] = {0, 0, 0, 0};
    for (int run = 0; run < 40; ++run) {
        sp::SwingTrajectory s(p);
        s.start(Eigen::Vector3d(-0.35, -0.1, 0.0));
        const double dt = 0.005;
        double T = 0.5 + 0.2 * U(rng);
        Eigen::Vector2d target(0.35, -0.1);
        double t = 0.0;
        for (int k = 1; t < T - 1e-12; ++k) {
            t = k * dt;
            // A push at a random cycle: shorter step, moved target.
            if (k == 20 + run) {
                T = std::max(t + 0.01, 0.2 + 0.1 * std::abs(U(rng)));
                target += Eigen::Vector2d(0.1 * U(rng), 0.2 * U(rng));
            }
            const sp::SwingState prev = s.state();
            const double t_prev = s.previousTime();
            const sp::SwingState& now = s.update(std::min(t, T), target, T);
            if (t >= T) break;
            ++statuses[static_cast<int>(s.heightStatus())];
            // The new polynomials start at the previous desired state (eq. 15 and 17).
            EXPECT_NEAR(s.segmentX().position(t_prev), prev.position_m.x(), 1e-10);
            EXPECT_NEAR(s.segmentX().velocity(t_prev), prev.velocity_m_s.x(), 1e-8);
            EXPECT_NEAR(s.segmentY().acceleration(t_prev), prev.acceleration_m_s2.y(), 1e-6);
            EXPECT_NEAR(s.vertical().position(t_prev), prev.position_m.z(), 1e-9);
            EXPECT_NEAR(s.vertical().velocity(t_prev), prev.velocity_m_s.z(), 1e-7);
            EXPECT_NEAR(s.vertical().acceleration(t_prev), prev.acceleration_m_s2.z(), 1e-4);
            // ... and end at the landing point at rest at T.
            EXPECT_NEAR(s.segmentX().position(T), target.x(), 1e-10);
            EXPECT_NEAR(s.segmentY().velocity(T), 0.0, 1e-8);
            EXPECT_NEAR(s.vertical().position(T), 0.0, 1e-9);
            EXPECT_NEAR(s.vertical().velocity(T), 0.0, 1e-7);
            // Height within bounds now and on the remaining swing.
            if (s.heightStatus() != sp::SwingHeightStatus::kBoundsDropped) {
                for (int i = 0; i <= 200; ++i) {
                    const double z = s.vertical().position(t_prev + (T - t_prev) * i / 200.0);
                    EXPECT_GE(z, -1e-5);
                    EXPECT_LE(z, p.max_height_m + 1e-5);
                }
            }
            EXPECT_GE(now.position_m.z(), -1e-5);
        }
        // Touchdown: on the target, at rest.
        const sp::SwingState& end = s.update(T, target, T);
        EXPECT_LT((end.position_m.head<2>() - target).norm(), 1e-12);
        EXPECT_EQ(end.position_m.z(), 0.0);
    }
    std::printf("[swing] statuses: optimal %d, start dropped %d, bounds dropped %d, failed %d\n",
                statuses[0], statuses[1], statuses[2], statuses[3]);
    EXPECT_EQ(statuses[3], 0);
    EXPECT_GT(statuses[0], statuses[1] + statuses[2]);
}

TEST(VerticalSwing, InvalidInputReported) {
    sp::VerticalSwingQp v(sp::SwingParams{});
    EXPECT_EQ(v.solve(0.1, std::nan(""), 0, 0, 0.4), sp::SwingHeightStatus::kFailed);
    EXPECT_EQ(v.solve(0.5, 0, 0, 0, 0.4), sp::SwingHeightStatus::kFailed);
}
