#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stride/actuation/actuator_control.hpp"
#include "stride/actuation/actuator_groups.hpp"
#include "stride/actuation/command_guard.hpp"

using namespace stride::actuation;

TEST(ActuatorControl, SetpointProducesDesiredTorqueThroughServoModel) {
    // A servo tau = K_c V_B K_p (q_d - q) (eq. 1) with a0 = 1 / K_c must produce tau_d at rest.
    ActuatorParams p;
    const double k_c = 0.02;
    p.a0_rad_per_nm_v = 1.0 / k_c;
    p.full_p_gain = 30.0;
    p.max_offset_rad = 10.0;
    JointSetpoint cmd{0.3, 0.0, 1.2, 0.5};
    const double v_b = 14.8;
    auto sp = servoSetpoint(cmd, v_b, p, true);
    EXPECT_DOUBLE_EQ(sp.p_gain, 15.0);
    const double tau = k_c * v_b * sp.p_gain * (sp.position_rad - cmd.position_rad);
    EXPECT_NEAR(tau, 1.2, 1e-12);
}

TEST(ActuatorControl, FrictionTermsFollowVelocitySignAndStribeck) {
    ActuatorParams p;
    p.a1_rad_s_per_rad_v = 0.5;
    p.a2_rad_v = 0.2;
    p.a3_rad_v = 0.4;
    p.stribeck_velocity_rad_s = 0.1;
    p.max_offset_rad = 10.0;
    const double v_b = 12.0;
    auto fwd = servoSetpoint({0.0, 1.0, 0.0, 1.0}, v_b, p, true);
    auto bwd = servoSetpoint({0.0, -1.0, 0.0, 1.0}, v_b, p, true);
    EXPECT_GT(fwd.position_rad, 0.0);
    EXPECT_NEAR(fwd.position_rad, -bwd.position_rad, 1e-15);
    const double beta = std::exp(-10.0);
    EXPECT_NEAR(fwd.position_rad, (0.5 + 0.2 * (1 - beta) + 0.4 * beta) / (v_b * p.full_p_gain),
                1e-15);
    EXPECT_DOUBLE_EQ(stribeckBeta(0.0, 0.1), 1.0);
    // Lower battery voltage needs a larger offset for the same torque.
    auto low_v = servoSetpoint({0.0, 1.0, 0.0, 1.0}, 0.5 * v_b, p, true);
    EXPECT_NEAR(low_v.position_rad, 2.0 * fwd.position_rad, 1e-15);
}

TEST(ActuatorControl, RawCommandAndGainFloor) {
    ActuatorParams p;
    p.a0_rad_per_nm_v = 10.0;
    auto sp = servoSetpoint({0.2, 1.0, 5.0, 0.0}, 12.0, p, false);
    EXPECT_DOUBLE_EQ(sp.position_rad, 0.2);
    EXPECT_DOUBLE_EQ(sp.p_gain, p.min_p_gain);
    auto bounded = servoSetpoint({0.2, 0.0, 1e6, 1.0}, 12.0, p, true);
    EXPECT_DOUBLE_EQ(bounded.position_rad, 0.2 + p.max_offset_rad);
}

namespace {
std::vector<JointLimit> twoJoints() {
    return {{"a", -1.0, 1.0, 5.0}, {"b", -0.5, 2.0, 5.0}};
}
GuardedCommand cmdOf(double a, double b) {
    GuardedCommand c;
    c.joints = {{a, 0, 0, 1.0}, {b, 0, 0, 1.0}};
    return c;
}
}  // namespace

TEST(CommandGuard, RejectsBadCommandsAndClamps) {
    CommandGuard g(twoJoints(), {});
    g.setHoldPose({0.0, 0.0});
    EXPECT_EQ(g.accept(cmdOf(0.0, std::numeric_limits<double>::quiet_NaN()), 0), "nan");
    EXPECT_EQ(g.accept(cmdOf(0.0, 5.0), 0), "range");
    GuardedCommand wrong_size;
    wrong_size.joints.resize(1);
    EXPECT_EQ(g.accept(wrong_size, 0), "size");
    EXPECT_EQ(g.mode(), GuardMode::WaitingForCommand);
    EXPECT_EQ(g.accept(cmdOf(0.0, -0.6), 0), "");
    EXPECT_DOUBLE_EQ(g.current(0).joints[1].position_rad, -0.5);  // clamped
    EXPECT_EQ(g.mode(), GuardMode::Commanded);
    EXPECT_EQ(g.accept(cmdOf(0.9, -0.5), 1000), "jump");
}

TEST(CommandGuard, TimeoutHoldsLastPoseWithoutFeedforward) {
    CommandGuardParams params;
    params.command_timeout_s = 0.1;
    CommandGuard g(twoJoints(), params);
    auto c = cmdOf(0.2, 0.3);
    c.joints[0].feedforward_torque_nm = 2.0;
    c.joints[0].compliance = 0.1;
    c.use_feedforward = true;
    ASSERT_EQ(g.accept(c, 0), "");
    EXPECT_TRUE(g.current(50000).use_feedforward);
    const auto& held = g.current(200000);
    EXPECT_EQ(g.mode(), GuardMode::TimedOutHolding);
    EXPECT_DOUBLE_EQ(held.joints[0].position_rad, 0.2);
    EXPECT_DOUBLE_EQ(held.joints[0].feedforward_torque_nm, 0.0);
    EXPECT_DOUBLE_EQ(held.joints[0].compliance, params.safe_compliance);
    EXPECT_FALSE(held.use_feedforward);
    // Commands resume.
    ASSERT_EQ(g.accept(cmdOf(0.25, 0.3), 300000), "");
    EXPECT_EQ(g.current(300000).joints[0].position_rad, 0.25);
    g.setEStop(true);
    g.current(300001);
    EXPECT_EQ(g.mode(), GuardMode::EStopHolding);
}

TEST(CommandGuard, WaitsHoldingMeasuredPose) {
    CommandGuard g(twoJoints(), {});
    g.setHoldPose({0.4, 3.0});
    const auto& h = g.current(0);
    EXPECT_EQ(g.mode(), GuardMode::WaitingForCommand);
    EXPECT_DOUBLE_EQ(h.joints[0].position_rad, 0.4);
    EXPECT_DOUBLE_EQ(h.joints[1].position_rad, 2.0);
}

TEST(ActuatorGroups, GroupsOverrideTheDefaultsPerJoint) {
    ActuatorParams leg;
    leg.a0_rad_per_nm_v = 5.1;
    ActuatorParams arm = leg;
    arm.a0_rad_per_nm_v = 13.6;
    const std::vector<std::string> joints = {"hip", "knee", "shoulder", "elbow"};
    const auto p = paramsPerJoint(joints, leg, {{"arm", {"elbow", "shoulder"}, arm}});
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[0].a0_rad_per_nm_v, 5.1);
    EXPECT_EQ(p[1].a0_rad_per_nm_v, 5.1);
    EXPECT_EQ(p[2].a0_rad_per_nm_v, 13.6);
    EXPECT_EQ(p[3].a0_rad_per_nm_v, 13.6);
    EXPECT_EQ(paramsPerJoint(joints, leg, {}).size(), 4u);
    try {
        paramsPerJoint(joints, leg, {{"arm", {"elbow", "wrist"}, arm}});
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("unknown joint 'wrist'"), std::string::npos);
    }
    try {
        paramsPerJoint(joints, leg, {{"arm", {"elbow"}, arm}, {"other", {"elbow"}, arm}});
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("already in group 'arm'"), std::string::npos);
    }
}
