// servoCommand: the servo bus command of each guarded command mode, per joint: position robots
// the eq. (3) setpoint, torque robots the clamped joint torque on the measured state (the clamp
// flagged), the damping mode holding where the joints are; a mode leaves nothing of the previous.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "stride/actuation/servo_command.hpp"
#include "stride/actuation/torque_command.hpp"

namespace sa = stride::actuation;

namespace {

constexpr std::size_t kJoints = 5;

sa::GuardedCommand command(sa::CommandMode mode) {
    sa::GuardedCommand c;
    c.mode = mode;
    c.use_feedforward = true;
    for (std::size_t i = 0; i < kJoints; ++i) {
        const double x = static_cast<double>(i) - 2.0;  // -2 .. 2: both signs, and zero
        c.joints.push_back({0.1 * x, 0.5 * x, 3.0 * x, 0.2 + 0.15 * static_cast<double>(i),
                            40.0 + 10.0 * x, 1.0 + 0.2 * x});
    }
    return c;
}

sa::MeasuredJoints measured() {
    sa::MeasuredJoints m;
    for (std::size_t i = 0; i < kJoints; ++i) {
        m.position_rad.push_back(0.03 * static_cast<double>(i));
        m.velocity_rad_s.push_back(-0.2 + 0.1 * static_cast<double>(i));
    }
    m.battery_voltage_v = 14.8;
    return m;
}

std::vector<sa::ActuatorParams> actuators() {
    std::vector<sa::ActuatorParams> a(kJoints);
    for (std::size_t i = 0; i < kJoints; ++i) {
        a[i].a0_rad_per_nm_v = 0.01 * static_cast<double>(i + 1);
        a[i].a1_rad_s_per_rad_v = 0.002;
        a[i].a2_rad_v = 0.003;
    }
    return a;
}

// Torque limits that clamp some joints' demanded torques and not others.
std::vector<sa::JointLimit> limits() {
    std::vector<sa::JointLimit> l(kJoints);
    for (std::size_t i = 0; i < kJoints; ++i) l[i].max_torque_nm = 2.0 + 2.0 * i;
    return l;
}

}  // namespace

TEST(ServoCommand, PositionModeIsTheActuatorSchemeSetpointOfEveryJoint) {
    for (const bool ff : {true, false}) {
        auto cmd = command(sa::CommandMode::kPosition);
        cmd.use_feedforward = ff;
        sa::ServoCommand out(kJoints);
        sa::servoCommand(cmd, measured(), actuators(), limits(), out);
        EXPECT_EQ(out.mode, sa::CommandMode::kPosition);
        for (std::size_t i = 0; i < kJoints; ++i) {
            const auto sp = sa::servoSetpoint(cmd.joints[i], 14.8, actuators()[i], ff);
            EXPECT_EQ(out.position_rad[i], sp.position_rad) << i;
            EXPECT_EQ(out.p_gain[i], sp.p_gain) << i;
            EXPECT_EQ(out.torque_nm[i], 0.0);
            EXPECT_EQ(out.damping_nm_s_rad[i], 0.0);
            EXPECT_FALSE(out.torque_saturated[i]);
        }
    }
}

TEST(ServoCommand, TorqueModeIsTheClampedJointTorqueOnTheMeasuredStateAndFlagsTheClamp) {
    const auto cmd = command(sa::CommandMode::kTorque);
    const auto m = measured();
    sa::ServoCommand out(kJoints);
    sa::servoCommand(cmd, m, actuators(), limits(), out);
    EXPECT_EQ(out.mode, sa::CommandMode::kTorque);
    int clamped = 0;
    for (std::size_t i = 0; i < kJoints; ++i) {
        const auto t = sa::jointTorque(cmd.joints[i], m.position_rad[i], m.velocity_rad_s[i],
                                       limits()[i].max_torque_nm);
        EXPECT_EQ(out.torque_nm[i], t.torque_nm) << i;
        EXPECT_EQ(out.torque_saturated[i], t.saturated) << i;
        EXPECT_LE(std::abs(out.torque_nm[i]), limits()[i].max_torque_nm) << i;
        EXPECT_EQ(out.position_rad[i], cmd.joints[i].position_rad) << i;
        EXPECT_EQ(out.p_gain[i], 0.0);
        EXPECT_EQ(out.damping_nm_s_rad[i], 0.0);
        clamped += t.saturated ? 1 : 0;
    }
    EXPECT_GT(clamped, 0);                          // the set-up clamps some joints ...
    EXPECT_LT(clamped, static_cast<int>(kJoints));  // ... and not all
}

TEST(ServoCommand, DampingModeHoldsWhereTheJointsAreWithTheCommandsDamping) {
    // After a saturated torque command: nothing of it is left.
    const auto m = measured();
    sa::ServoCommand out(kJoints);
    sa::servoCommand(command(sa::CommandMode::kTorque), m, actuators(), limits(), out);
    const auto cmd = command(sa::CommandMode::kDamping);
    sa::servoCommand(cmd, m, actuators(), limits(), out);
    EXPECT_EQ(out.mode, sa::CommandMode::kDamping);
    for (std::size_t i = 0; i < kJoints; ++i) {
        EXPECT_EQ(out.position_rad[i], m.position_rad[i]) << i;
        EXPECT_EQ(out.damping_nm_s_rad[i], cmd.joints[i].damping_nm_s_rad) << i;
        EXPECT_EQ(out.torque_nm[i], 0.0) << i;
        EXPECT_EQ(out.p_gain[i], 0.0) << i;
        EXPECT_FALSE(out.torque_saturated[i]) << i;
    }
}

TEST(ServoCommand, JointCountsThatDifferAreRefused) {
    const auto cmd = command(sa::CommandMode::kPosition);
    sa::ServoCommand out(kJoints);
    auto m = measured();
    m.velocity_rad_s.pop_back();
    EXPECT_THROW(sa::servoCommand(cmd, m, actuators(), limits(), out), std::invalid_argument);
    auto a = actuators();
    a.pop_back();
    EXPECT_THROW(sa::servoCommand(cmd, measured(), a, limits(), out), std::invalid_argument);
    auto l = limits();
    l.push_back({});
    EXPECT_THROW(sa::servoCommand(cmd, measured(), actuators(), l, out), std::invalid_argument);
    sa::ServoCommand small(kJoints - 1);
    EXPECT_THROW(sa::servoCommand(cmd, measured(), actuators(), limits(), small),
                 std::invalid_argument);
}
