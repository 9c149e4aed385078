// The metric command map (command_map.hpp): the per-axis calibration for single-axis commands,
// the combined-command model's inverse, and its drift and loss compensation.

#include <gtest/gtest.h>

#include <cmath>

#include "stride/common/params.hpp"
#include "stride/gait/command_map.hpp"
#include "stride/gait/gait_command.hpp"

using namespace stride::gait;

namespace {

MetricCommandMapParams combinedExample() {
    MetricCommandMapParams p;
    p.side_loss_per_forward = 1.0;
    p.turn_loss_per_forward = 0.8;
    p.side_drift_forward_m_s = -0.02;
    p.side_drift_backward_m_s = -0.01;
    p.yaw_drift_forward_rad_s = 0.01;
    p.yaw_drift_backward_rad_s = -0.012;
    p.side_drift_per_forward_turn_m_s = 0.03;
    p.yaw_drift_per_forward_side_rad_s = 0.1;
    return p;
}

}  // namespace

TEST(CommandMap, PerAxisCalibrationWithoutCombinedTerms) {
    MetricCommandMapParams p;
    p.combined = false;
    const GaitCommand g = toGaitCommand(0.1, -0.05, 0.3, p);
    EXPECT_NEAR(g.x, 0.1 / p.max_forward_m_s, 1e-12);
    EXPECT_NEAR(g.y, -0.05 / p.max_sideways_m_s, 1e-12);
    EXPECT_NEAR(g.z, 0.3 / p.max_turn_rad_s, 1e-12);
    EXPECT_NEAR(toGaitCommand(-0.1, 0, 0, p).x, -0.1 / p.max_backward_m_s, 1e-12);
    // The combined terms leave a pure side step or turn (v_g.x = 0) on the per-axis map.
    const MetricCommandMapParams c = combinedExample();
    const GaitCommand s = toGaitCommand(0.0, 0.04, -0.15, c);
    EXPECT_NEAR(s.y, 0.04 / c.max_sideways_m_s, 1e-12);
    EXPECT_NEAR(s.z, -0.15 / c.max_turn_rad_s, 1e-12);
}

TEST(CommandMap, InvertsTheCombinedModel) {
    const MetricCommandMapParams p = combinedExample();
    int n = 0;
    for (double vx = -0.15; vx <= 0.2; vx += 0.05)
        for (double vy = -0.06; vy <= 0.06; vy += 0.03)
            for (double wz = -0.2; wz <= 0.2; wz += 0.1) {
                const GaitCommand g = toGaitCommand(vx, vy, wz, p);
                double x = 0, y = 0, z = 0;
                toMetric(g, p, x, y, z);
                EXPECT_NEAR(x, vx, 1e-12);
                EXPECT_NEAR(y, vy, 1e-12);
                EXPECT_NEAR(z, wz, 1e-12);
                ++n;
            }
    EXPECT_GT(n, 100);
}

TEST(CommandMap, CompensatesTheLossAndTheDriftOfWalking) {
    const MetricCommandMapParams p = combinedExample();
    // Forward + left: a larger side step than the same side step alone, by 1 / (1 - c |g_x|),
    // plus the forward walk's lateral drift.
    const double gx = 0.08 / p.max_forward_m_s;
    MetricCommandMapParams uncoupled = p;
    uncoupled.side_drift_per_forward_turn_m_s = 0.0;
    uncoupled.yaw_drift_per_forward_side_rad_s = 0.0;
    const GaitCommand mix = toGaitCommand(0.08, 0.04, 0.0, uncoupled);
    EXPECT_NEAR(mix.y,
                (0.04 - p.side_drift_forward_m_s * gx) /
                    (p.max_sideways_m_s * (1.0 - p.side_loss_per_forward * gx)),
                1e-12);
    EXPECT_GT(mix.y, toGaitCommand(0.0, 0.04, 0.0, uncoupled).y * 1.5);
    // Walking straight backward: the turn command cancels the backward yaw drift.
    const GaitCommand back = toGaitCommand(-0.1, 0.0, 0.0, p);
    double vx = 0, vy = 0, wz = 0;
    toMetric(back, p, vx, vy, wz);
    EXPECT_NEAR(wz, 0.0, 1e-12);
    // -0.012 rad/s per unit v_g.x < 0 is a counter-clockwise drift: a clockwise turn cancels it.
    EXPECT_LT(back.z, 0.0);
    // The loss factor is floored: a fast forward command does not ask for an unbounded turn.
    MetricCommandMapParams big = p;
    big.turn_loss_per_forward = 5.0;
    big.side_drift_per_forward_turn_m_s = 0.0;
    big.yaw_drift_per_forward_side_rad_s = 0.0;
    EXPECT_NEAR(toGaitCommand(0.2, 0.0, 0.1, big).z,
                (0.1 - big.yaw_drift_forward_rad_s) / (big.max_turn_rad_s * big.min_axis_gain),
                1e-12);
}

// The shipped calibration (Walking.MixProbe): a turn while walking forward gains up to
// max_axis_gain and no more, walking backward it keeps K_z; the couplings' signs cancel the
// measured drifts (forward + left side step turns left, a forward left turn drifts left).
TEST(CommandMap, ShippedTurnGainSaturatesAndCouplingsCancelTheDrifts) {
    const MetricCommandMapParams p;
    ASSERT_LT(p.turn_loss_per_forward, 0.0);
    MetricCommandMapParams gain_only = p;
    gain_only.side_drift_per_forward_turn_m_s = 0.0;
    gain_only.yaw_drift_per_forward_side_rad_s = 0.0;
    const double alone = toGaitCommand(0.0, 0.0, 0.15, p).z;
    const double gx_saturated = (p.max_axis_gain - 1.0) / -p.turn_loss_per_forward;
    double prev = alone;
    for (double vx = 0.01; vx <= 0.2001; vx += 0.01) {
        // The turn command falls as the gain rises, then stays at 1 / max_axis_gain of alone's.
        const double z = toGaitCommand(vx, 0.0, 0.15, gain_only).z;
        EXPECT_LT(z, prev) << vx;
        if (vx / p.max_forward_m_s >= gx_saturated)
            EXPECT_NEAR(z, alone / p.max_axis_gain, 1e-12) << vx;
        else
            EXPECT_GT(z, alone / p.max_axis_gain) << vx;
        prev = z + 1e-12;
        // With the couplings: the inverse still recovers the command.
        double x = 0, y = 0, w = 0;
        toMetric(toGaitCommand(vx, 0.0, 0.15, p), p, x, y, w);
        EXPECT_NEAR(y, 0.0, 1e-12);
        EXPECT_NEAR(w, 0.15, 1e-12);
    }
    // A straight forward + left side step asks for a right turn (it would turn left) and a
    // forward left turn for a right side step (it would drift left).
    EXPECT_LT(toGaitCommand(0.08, 0.04, 0.0, p).z, 0.0);
    EXPECT_GT(toGaitCommand(0.08, -0.04, 0.0, p).z, 0.0);
    EXPECT_LT(toGaitCommand(0.05, 0.0, 0.15, p).y, 0.0);
    EXPECT_GT(toGaitCommand(0.05, 0.0, -0.15, p).y, 0.0);
    // Backward: K_z (the turn gain is a forward-walking effect).
    GaitCommand back{};
    back.x = -0.5;
    back.z = 1.0;
    double x = 0, y = 0, w = 0;
    toMetric(back, p, x, y, w);
    EXPECT_NEAR(w, p.max_turn_rad_s + p.yaw_drift_backward_rad_s * back.x, 1e-12);
}

// Extreme couplings do not make the inverse singular: it still recovers the command.
TEST(CommandMap, StrongCouplingsStayInvertible) {
    MetricCommandMapParams p;
    p.side_drift_per_forward_turn_m_s = 0.2;
    p.yaw_drift_per_forward_side_rad_s = 0.5;
    for (double vx = -0.3; vx <= 0.4001; vx += 0.1)
        for (double vy = -0.1; vy <= 0.1001; vy += 0.05)
            for (double wz = -0.3; wz <= 0.3001; wz += 0.15) {
                const GaitCommand g = toGaitCommand(vx, vy, wz, p);
                ASSERT_TRUE(std::isfinite(g.y) && std::isfinite(g.z));
                double x = 0, y = 0, z = 0;
                toMetric(g, p, x, y, z);
                EXPECT_NEAR(y, vy, 1e-12);
                EXPECT_NEAR(z, wz, 1e-12);
            }
}

TEST(CommandMap, EveryParameterIsDeclaredOnce) {
    const auto table = stride::common::paramTable<MetricCommandMapParams>();
    EXPECT_EQ(table.size(), 15u);
    for (const auto& row : table) EXPECT_FALSE(row.doc.empty()) << row.name;
}
