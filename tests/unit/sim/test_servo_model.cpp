// Servo model: eq. (1)-(2) of the fused-angle paper, limits, and the servo acting in the world.
#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "stride/sim/servo_model.hpp"

#include <cmath>

using namespace stride::sim;
using stride::sim::test::kidParams;

TEST(ServoModel, TorqueIsKTimesVoltageTimesGainTimesError) {
    const ServoParams p = legServoParams();
    const ServoCommand cmd{0.52, 25.6, true};
    const ServoEffort e = ServoModel::evaluate(p, cmd, 0.50, 0.0, 15.0);
    // eq. (1): tau = K_c * V_B * K_p * (q_d - q)
    EXPECT_NEAR(e.motor_torque_nm, 0.196 * 15.0 * 25.6 * 0.02, 1e-12);
    // Lower battery: proportionally less torque for the same error.
    EXPECT_NEAR(ServoModel::evaluate(p, cmd, 0.50, 0.0, 12.0).motor_torque_nm,
                0.196 * 12.0 * 25.6 * 0.02, 1e-12);
    // Sign follows the error.
    EXPECT_LT(
        ServoModel::evaluate(p, ServoCommand{0.48, 25.6, true}, 0.50, 0.0, 15.0).motor_torque_nm,
        0.0);
}

TEST(ServoModel, TorqueSaturatesAtTheVoltageScaledStallTorque) {
    const ServoParams p = legServoParams();
    EXPECT_DOUBLE_EQ(
        ServoModel::evaluate(p, ServoCommand{2.0, 32.0, true}, 0.0, 0.0, 15.0).motor_torque_nm,
        8.0);
    EXPECT_DOUBLE_EQ(
        ServoModel::evaluate(p, ServoCommand{-2.0, 32.0, true}, 0.0, 0.0, 15.0).motor_torque_nm,
        -8.0);
    EXPECT_DOUBLE_EQ(
        ServoModel::evaluate(p, ServoCommand{2.0, 32.0, true}, 0.0, 0.0, 12.0).motor_torque_nm,
        6.4);
    EXPECT_DOUBLE_EQ(ServoModel::maxTorque(armServoParams(), 15.0), 3.0);
    // Back-EMF: the available torque falls to zero at the no-load speed.
    const double b = ServoModel::backEmfDamping(p);
    EXPECT_NEAR(8.0 - b * ServoModel::noLoadVelocity(p, 15.0), 0.0, 1e-12);
}

TEST(ServoModel, FrictionIsViscousPlusCoulombWithStribeckAndLimpKeepsOnlyFriction) {
    const ServoParams p = legServoParams();
    // At rest the breakaway torque, at speed Coulomb + viscous.
    EXPECT_NEAR(ServoModel::friction(p, 1e-9), p.friction.static_nm, 1e-6);
    EXPECT_NEAR(ServoModel::friction(p, 2.0),
                p.friction.viscous_nm_s_rad * 2.0 + p.friction.coulomb_nm +
                    (p.friction.static_nm - p.friction.coulomb_nm) *
                        std::exp(-2.0 / p.friction.stribeck_rad_s),
                1e-12);
    EXPECT_NEAR(ServoModel::friction(p, -2.0), -ServoModel::friction(p, 2.0), 1e-12);

    const ServoEffort limp =
        ServoModel::evaluate(p, ServoCommand{1.0, 32.0, false}, 0.0, 1.5, 15.0);
    EXPECT_EQ(limp.motor_torque_nm, 0.0);
    EXPECT_NEAR(limp.resist_torque_nm, ServoModel::friction(p, 1.5), 1e-12);
    const ServoEffort on = ServoModel::evaluate(p, ServoCommand{1.0, 32.0, true}, 0.0, 1.5, 15.0);
    EXPECT_NEAR(on.resist_torque_nm,
                ServoModel::friction(p, 1.5) + ServoModel::backEmfDamping(p) * 1.5, 1e-12);
}

TEST(ServoModel, EncoderQuantisationAndTemperature) {
    const ServoParams p = legServoParams();
    const double step = 2.0 * M_PI / 4096.0;
    EXPECT_NEAR(ServoModel::quantize(p, 0.3 * step), 0.0, 1e-15);
    EXPECT_NEAR(ServoModel::quantize(p, 10.6 * step), 11.0 * step, 1e-12);
    double t = 25.0;
    for (int i = 0; i < 100000; ++i) t = ServoModel::updateTemperature(p, t, 2.0, 0.1);  // 10^4 s
    EXPECT_NEAR(t, 25.0 + p.heating_c_per_nm2 * 4.0, 1e-3);
}

TEST(ServoModel, BadParametersAreRejected) {
    ServoParams p;
    p.max_velocity_rad_s = 0.0;
    try {
        p.validate("joint 'x'");
        FAIL();
    } catch (const SimError& e) {
        EXPECT_NE(std::string(e.what()).find("max_velocity_rad_s"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("joint 'x'"), std::string::npos);
    }
}

namespace {

// Gravity torque about a joint axis of everything distal to it (what the servo must hold).
double gravityTorque(const World& w, const std::string& joint) {
    const RobotDescription& d = w.description();
    const int jb = d.bodyOfJoint(joint);
    const Eigen::Isometry3d jf = w.linkPose(d.bodies[static_cast<std::size_t>(jb)].link);
    const Eigen::Vector3d axis = jf.linear() * d.bodies[static_cast<std::size_t>(jb)].axis;
    double tau = 0.0;
    for (std::size_t b = 1; b < d.bodies.size(); ++b) {
        int a = static_cast<int>(b);
        while (a > 0 && a != jb) a = d.bodies[static_cast<std::size_t>(a)].parent;
        if (a != jb) continue;
        const Eigen::Vector3d c = w.linkPose(d.bodies[b].link) * d.bodies[b].com_m;
        tau += (c - jf.translation())
                   .cross(d.bodies[b].mass_kg * Eigen::Vector3d(0, 0, -9.81))
                   .dot(axis);
    }
    return -tau;  // the servo opposes gravity
}

}  // namespace

TEST(ServoInWorld, HoldsAnArmAgainstGravityWithTheExpectedTorqueAndError) {
    WorldParams p = kidParams();
    p.imu = ImuParams::ideal();
    World w(p);
    w.holdTrunk(true, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero());
    std::vector<ServoCommand> cmd(w.numJoints(), ServoCommand{0.0, 20.0, true});
    const std::size_t sp = w.jointIndex("left_shoulder_pitch");
    cmd[sp].position_rad = -M_PI / 2;  // arm forward, horizontal
    cmd[sp].p_gain = 32.0;
    w.setServoCommand(cmd);
    w.step(3000);
    const ServoReading r = w.servos()[sp];
    const double tau_g = gravityTorque(w, "left_shoulder_pitch");
    EXPECT_GT(std::abs(tau_g), 0.5);  // ~0.7 N m for the straight arm
    const ServoParams& arm = w.params().servos[sp];
    // Static friction may carry part of the load; the encoder step adds a little.
    const double slack =
        arm.friction.static_nm + 0.0735 * 15.0 * 32.0 * arm.position_resolution_rad;
    EXPECT_NEAR(r.torque_nm, tau_g, slack);
    EXPECT_NEAR(-M_PI / 2 - r.position_rad, tau_g / (0.0735 * 15.0 * 32.0),
                slack / (0.0735 * 15.0 * 32.0) + 1e-3);
    EXPECT_GT(r.temperature_c, 25.0);
}

TEST(ServoInWorld, VelocityStaysBelowTheNoLoadSpeed) {
    WorldParams p = kidParams();
    World w(p);
    w.holdTrunk(true, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero());
    std::vector<ServoCommand> cmd(w.numJoints(), ServoCommand{0.0, 20.0, true});
    const std::size_t hy = w.jointIndex("left_hip_yaw");
    cmd[hy] = ServoCommand{0.8, 1000.0, true};  // saturated the whole way
    w.setServoCommand(cmd);
    double vmax = 0.0;
    for (int i = 0; i < 400; ++i) {
        w.step();
        vmax = std::max(vmax, std::abs(w.servos()[hy].velocity_rad_s));
    }
    const double v0 = ServoModel::noLoadVelocity(p.servos[hy], p.battery_voltage_v);
    EXPECT_LT(vmax, v0);
    EXPECT_GT(vmax, 0.5 * v0);  // it does get going
    EXPECT_NEAR(w.truth().joint_pos_rad[hy], 0.8, 0.01);
}

TEST(ServoInWorld, TorqueOffIsLimpAndTheRobotFalls) {
    World w(kidParams());
    std::vector<ServoCommand> cmd = stride::sim::test::kidConfig().haltCommands();
    for (auto& c : cmd) c.torque_enabled = false;
    w.setServoCommand(cmd);
    w.step(3000);
    EXPECT_TRUE(w.truth().fallen);
    for (const auto& r : w.servos()) EXPECT_EQ(r.torque_nm, 0.0);
}

TEST(ServoInWorld, HighestFirmwareGainStaysStableOnALightFoot) {
    // p_gain 254 on the ankles (foot in the air): the stiffness cap keeps the explicit servo
    // spring stable where the real servo's rotor inertia would. With the encoder step the servos
    // buzz by a tick or two (as real ones do at such gains); without it they are still.
    for (const bool quantised : {true, false}) {
        WorldParams p = kidParams();
        if (!quantised) {
            for (auto& s : p.servos) s.position_resolution_rad = 0.0;
        }
        World w(p);
        w.holdTrunk(true, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero());
        auto cmd = stride::sim::test::kidConfig().haltCommands();
        for (auto& c : cmd) c.p_gain = 254.0;
        w.setServoCommand(cmd);
        w.step(1000);
        double vmax = 0.0, emax = 0.0;
        for (int i = 0; i < 1000; ++i) {
            w.step();
            const Truth t = w.truth();
            for (std::size_t j = 0; j < cmd.size(); ++j) {
                vmax = std::max(vmax, std::abs(t.joint_vel_rad_s[j]));
                emax = std::max(emax, std::abs(t.joint_pos_rad[j] - cmd[j].position_rad));
            }
        }
        EXPECT_LT(emax, quantised ? 0.01 : 0.002) << quantised;
        EXPECT_LT(vmax, quantised ? 2.0 : 1e-3) << quantised;
    }
    // Normal gains are never capped: the torque is exactly eq. (1).
    const ServoParams p = legServoParams();
    EXPECT_DOUBLE_EQ(ServoModel::evaluate(p, ServoCommand{0.01, 32.0, true}, 0.0, 0.0, 15.0, 1e9)
                         .motor_torque_nm,
                     0.196 * 15.0 * 32.0 * 0.01);
    EXPECT_DOUBLE_EQ(ServoModel::evaluate(p, ServoCommand{0.01, 32.0, true}, 0.0, 0.0, 15.0, 50.0)
                         .motor_torque_nm,
                     0.5);
}
