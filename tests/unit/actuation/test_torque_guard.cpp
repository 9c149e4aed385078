// The command guard of a torque-controlled robot (the adult biped): torque commands only, bad
// values rejected, and the safe state is the drives' damping mode (before the first command, on a
// timeout, on an e-stop), never a limp robot. The joint torque law and its saturation.
#include <gtest/gtest.h>

#include <limits>

#include "stride/actuation/command_guard.hpp"
#include "stride/actuation/torque_command.hpp"

using namespace stride::actuation;

namespace {

std::vector<JointLimit> torqueJoints() {
    return {{"knee", -0.05, 2.3, 8.0, 150.0, 60.0}, {"ankle_yaw", -0.6, 0.6, 8.0, 40.0, 5.0}};
}

CommandGuardParams torqueParams() {
    CommandGuardParams p;
    p.control = ControlMode::kTorque;
    p.command_timeout_s = 0.1;
    return p;
}

GuardedCommand torqueCmd(double tau0, double tau1) {
    GuardedCommand c;
    c.mode = CommandMode::kTorque;
    c.joints.resize(2);
    c.joints[0].feedforward_torque_nm = tau0;
    c.joints[1].feedforward_torque_nm = tau1;
    c.joints[0].position_rad = 0.4;
    c.joints[0].stiffness_nm_rad = 300.0;
    c.joints[0].damping_nm_s_rad = 10.0;
    return c;
}

void expectDamping(const GuardedCommand& c) {
    ASSERT_EQ(c.mode, CommandMode::kDamping);
    ASSERT_EQ(c.joints.size(), 2u);
    EXPECT_DOUBLE_EQ(c.joints[0].damping_nm_s_rad, 60.0);
    EXPECT_DOUBLE_EQ(c.joints[1].damping_nm_s_rad, 5.0);
    EXPECT_DOUBLE_EQ(c.joints[0].feedforward_torque_nm, 0.0);
    EXPECT_DOUBLE_EQ(c.joints[0].stiffness_nm_rad, 0.0);
}

}  // namespace

TEST(TorqueGuard, DampingModeUntilTheFirstCommandThenTheCommand) {
    CommandGuard g(torqueJoints(), torqueParams());
    g.setHoldPose({0.4, 0.0});  // ignored: the safe state needs no pose
    expectDamping(g.current(0));
    EXPECT_EQ(g.mode(), GuardMode::WaitingForCommand);
    EXPECT_STREQ(g.stateText(), "waiting for JOINT_CMD: damping mode");
    ASSERT_EQ(g.accept(torqueCmd(20.0, -1.0), 1000), "");
    const auto& c = g.current(2000);
    EXPECT_EQ(g.mode(), GuardMode::Commanded);
    EXPECT_EQ(c.mode, CommandMode::kTorque);
    EXPECT_DOUBLE_EQ(c.joints[0].feedforward_torque_nm, 20.0);
    EXPECT_DOUBLE_EQ(c.joints[0].stiffness_nm_rad, 300.0);
}

TEST(TorqueGuard, RejectsPositionCommandsNanAndOutOfRangeGains) {
    CommandGuard g(torqueJoints(), torqueParams());
    GuardedCommand pos = torqueCmd(0, 0);
    pos.mode = CommandMode::kPosition;
    EXPECT_EQ(g.accept(pos, 0), "mode");
    GuardedCommand damp = torqueCmd(0, 0);
    damp.mode = CommandMode::kDamping;  // the safe state is the guard's, not a controller's
    EXPECT_EQ(g.accept(damp, 0), "mode");
    EXPECT_EQ(g.accept(torqueCmd(std::numeric_limits<double>::quiet_NaN(), 0), 0), "nan");
    EXPECT_EQ(g.accept(torqueCmd(0, std::numeric_limits<double>::infinity()), 0), "nan");
    auto neg = torqueCmd(0, 0);
    neg.joints[1].damping_nm_s_rad = -1.0;
    EXPECT_EQ(g.accept(neg, 0), "range");
    auto stiff = torqueCmd(0, 0);
    stiff.joints[0].stiffness_nm_rad = 1e6;
    EXPECT_EQ(g.accept(stiff, 0), "range");
    auto far = torqueCmd(0, 0);
    far.joints[0].position_rad = 4.0;  // PD target far outside the joint range
    EXPECT_EQ(g.accept(far, 0), "range");
    expectDamping(g.current(0));  // nothing accepted: still the safe state
    // And a position robot refuses torque commands.
    CommandGuard pg(torqueJoints(), CommandGuardParams{});
    EXPECT_EQ(pg.accept(torqueCmd(0, 0), 0), "mode");
}

TEST(TorqueGuard, TimeoutAndEStopFallBackToDampingAndCommandsResume) {
    CommandGuard g(torqueJoints(), torqueParams());
    ASSERT_EQ(g.accept(torqueCmd(20.0, -1.0), 0), "");
    EXPECT_EQ(g.current(50000).mode, CommandMode::kTorque);
    expectDamping(g.current(150000));  // 0.15 s > 0.1 s timeout
    EXPECT_EQ(g.mode(), GuardMode::TimedOutHolding);
    EXPECT_STREQ(g.stateText(), "JOINT_CMD timeout: damping mode");
    ASSERT_EQ(g.accept(torqueCmd(25.0, 0.0), 200000), "");
    EXPECT_DOUBLE_EQ(g.current(200000).joints[0].feedforward_torque_nm, 25.0);
    g.setEStop(true);
    expectDamping(g.current(200001));
    EXPECT_EQ(g.mode(), GuardMode::EStopHolding);
    g.setEStop(false);
    ASSERT_EQ(g.accept(torqueCmd(25.0, 0.0), 200002), "");
    EXPECT_EQ(g.current(200003).mode, CommandMode::kTorque);
}

TEST(TorqueGuard, JumpCheckOnlyWhereThePdTargetMatters) {
    CommandGuard g(torqueJoints(), torqueParams());
    ASSERT_EQ(g.accept(torqueCmd(0, 0), 0), "");
    g.current(0);
    auto jump = torqueCmd(0, 0);
    jump.joints[0].position_rad = 1.5;  // 1.1 rad step with stiffness 300: a glitch
    EXPECT_EQ(g.accept(jump, 1000), "jump");
    auto free = torqueCmd(0, 0);
    free.joints[1].position_rad = 0.55;  // joint 1 has no stiffness: its position is unused
    EXPECT_EQ(g.accept(free, 1000), "");
}

TEST(JointTorque, IsFeedforwardPlusPdClampedToTheLimit) {
    JointSetpoint sp;
    sp.feedforward_torque_nm = 10.0;
    sp.position_rad = 0.5;
    sp.velocity_rad_s = 1.0;
    sp.stiffness_nm_rad = 100.0;
    sp.damping_nm_s_rad = 4.0;
    auto t = jointTorque(sp, 0.4, 0.5, 150.0);
    EXPECT_DOUBLE_EQ(t.torque_nm, 10.0 + 100.0 * 0.1 + 4.0 * 0.5);
    EXPECT_FALSE(t.saturated);
    t = jointTorque(sp, -1.0, 0.0, 150.0);  // 10 + 150 + 4 = 164 > 150
    EXPECT_DOUBLE_EQ(t.torque_nm, 150.0);
    EXPECT_DOUBLE_EQ(t.demanded_nm, 164.0);
    EXPECT_TRUE(t.saturated);
    sp.feedforward_torque_nm = -400.0;
    t = jointTorque(sp, 0.5, 1.0, 150.0);
    EXPECT_DOUBLE_EQ(t.torque_nm, -150.0);
    EXPECT_TRUE(t.saturated);
    // No PD: the feed-forward passes unchanged.
    JointSetpoint ff;
    ff.feedforward_torque_nm = 33.0;
    EXPECT_DOUBLE_EQ(jointTorque(ff, 1.0, -2.0, 40.0).torque_nm, 33.0);
}
