// Event-based steering on the kid robot (steering paper §7, issue 16 item 5; issue 19 item 2):
// the full group in lockstep with the closed-loop gait on the step plan and the steering overlay
// (config/overlays/closed-loop.yaml + step-plan.yaml + steering.yaml). The scenario player sends
// NAV_GOAL (config/scenarios/steer_turn_round.yaml): direction 180° at 4 s, destination
// (−1.9, 0.4) m at 20 s. From SIM_TRUTH: no fall; the trunk heading turns round to 180°; the
// robot passes within a radius of the destination. The planner's frame is its odometry, with the
// origin at the standing robot's CoM: the truth is taken relative to the base at the start.

#include <gtest/gtest.h>

#include <stride/sim_truth_t.hpp>
#include <stride/step_plan_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "harness.hpp"

using namespace stride::testing;

namespace {

double yawOf(const double q[4]) {
    return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

// Heading error bound at the end of the turn, and destination radius (the planner's arrival
// radius is 0.15 m; odometry drift over ~30 s of walking adds to it).
constexpr double kHeadingTolDeg = 15.0;
constexpr double kDestinationRadius_m = 0.3;
constexpr double kDestination_m[2] = {-1.9, 0.4};  // as in the scenario

}  // namespace

TEST(Steering, KidTurnsRoundThenWalksToADestinationOnThePlan) {
    const std::string o = sourceDir() + "/config/overlays/";
    const auto run = runGroup("steer_turn_round", "steer_turn_round",
                              {"CONFIG_OVERLAY=" + o + "closed-loop.yaml:" + o +
                               "step-plan.yaml:" + o + "steering.yaml"});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    const LogReader log(run.logPath());
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    const auto plans = log.decode<stride::step_plan_t>("STEP_PLAN");
    ASSERT_GT(truth.size(), 1000u);
    const double x0 = truth.front().base_pos_m[0], y0 = truth.front().base_pos_m[1];
    const double yaw0 = yawOf(truth.front().base_quat_wxyz);

    bool fell = false;
    double fell_at = -1, last_t = 0;
    double heading_sin = 0, heading_cos = 0;  // mean direction over [17, 20] s
    double min_dist = 1e9, min_dist_t = -1;
    for (const auto& t : truth) {
        const double ts = t.utime * 1e-6;
        last_t = ts;
        if (t.fallen && !fell) fell = true, fell_at = ts;
        const double yaw = yawOf(t.base_quat_wxyz) - yaw0;
        if (ts >= 17.0 && ts <= 20.0) heading_sin += std::sin(yaw), heading_cos += std::cos(yaw);
        if (ts >= 20.0) {
            // Base relative to the start, in the start heading's frame (the planner's frame).
            const double dx = t.base_pos_m[0] - x0, dy = t.base_pos_m[1] - y0;
            const double px = std::cos(yaw0) * dx + std::sin(yaw0) * dy;
            const double py = -std::sin(yaw0) * dx + std::cos(yaw0) * dy;
            const double d = std::hypot(px - kDestination_m[0], py - kDestination_m[1]);
            if (d < min_dist) min_dist = d, min_dist_t = ts;
        }
    }
    const double heading_deg = std::atan2(heading_sin, heading_cos) * 180.0 / M_PI;
    double max_landing_yaw = 0.0;
    for (const auto& p : plans)
        if (p.valid) max_landing_yaw = std::max(max_landing_yaw, std::abs(p.landing_yaw_rad));
    std::printf(
        "steering: heading over [17, 20] s %.1f deg (target 180), closest to the "
        "destination (%.1f, %.1f) %.3f m at t = %.1f s, largest planned turn %.2f deg/step, "
        "fell %d at %.1f s, run to %.1f s\n",
        heading_deg, kDestination_m[0], kDestination_m[1], min_dist, min_dist_t,
        max_landing_yaw * 180.0 / M_PI, fell, fell_at, last_t);
    EXPECT_FALSE(fell) << "fell at " << fell_at << " s";
    EXPECT_LT(180.0 - std::abs(heading_deg), kHeadingTolDeg);
    EXPECT_LT(min_dist, kDestinationRadius_m);
    // The per-step turn is the saturated error of eq. (51): at most Q_sat = 9°.
    EXPECT_LE(max_landing_yaw, 9.0 * M_PI / 180.0 + 1e-9);
    EXPECT_GT(max_landing_yaw, 8.0 * M_PI / 180.0);  // saturated while turning round
}
