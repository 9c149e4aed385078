// The Bullet world with the kid robot: standing, contact, pushes, terrain, trunk hold,
// determinism, argument errors. Prints the stepping speed (no timing asserts).
#include <gtest/gtest.h>

#include "sim_test_util.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>

using namespace stride::sim;
using stride::sim::test::kidConfig;
using stride::sim::test::kidParams;

namespace {

std::unique_ptr<World> standingRobot(WorldParams p = kidParams()) {
    auto w = std::make_unique<World>(p);
    w->setServoCommand(kidConfig().haltCommands());
    return w;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

// THE key test: the robot, reset to its halt pose with the servos holding it (p gains from
// robot.yaml), stands for 10 s without falling, sagging or sliding.
TEST(World, StandsTenSecondsInTheHaltPose) {
    auto w = standingRobot();
    const Truth t0 = w->truth();
    EXPECT_FALSE(t0.fallen);
    // Reset placed the feet on the floor: no drop.
    EXPECT_NEAR(t0.feet[0].sole_pos_m.z(), 0.0, 1e-6);
    EXPECT_NEAR(t0.feet[1].sole_pos_m.z(), 0.0, 1e-6);

    std::vector<double> height;
    double max_slide = 0.0, max_tilt = 0.0;
    const std::clock_t c0 = std::clock();
    const auto w0 = std::chrono::steady_clock::now();
    const int steps = 10000;
    for (int i = 0; i < steps; ++i) {
        w->step();
        const Truth t = w->truth();
        ASSERT_FALSE(t.fallen) << "fell at t = " << t.time_s;
        height.push_back(t.base_pos_m.z());
        for (int f = 0; f < 2; ++f) {
            const Eigen::Vector3d d = t.feet[static_cast<std::size_t>(f)].sole_pos_m -
                                      t0.feet[static_cast<std::size_t>(f)].sole_pos_m;
            max_slide = std::max(max_slide, d.head<2>().norm());
        }
        max_tilt = std::max(max_tilt, t.base_quat.angularDistance(Eigen::Quaterniond::Identity()));
    }
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    // From 0.5 s on (the servos' initial sag under load is over by then).
    const std::vector<double> settled(height.begin() + 500, height.end());
    const double drift = settled.back() - settled.front();
    const double sd = stddev(settled);
    std::cout << "[ stand ] trunk height " << t0.base_pos_m.z() << " -> " << height.back()
              << " m (initial sag " << (t0.base_pos_m.z() - settled.front()) * 1e3
              << " mm), settled std " << sd * 1e3 << " mm, drift " << drift * 1e3
              << " mm, max foot slide " << max_slide * 1e3 << " mm, max tilt " << max_tilt
              << " rad\n";
    std::cout << "[ speed ] " << steps / cpu_s << " steps/s CPU, " << steps / wall_s
              << " steps/s wall (" << steps * w->timeStep_s() / wall_s << "x real time, "
              << "incl. truth() every step)\n";
    EXPECT_LT(sd, 0.002);
    EXPECT_LT(std::abs(drift), 0.005);
    EXPECT_LT(max_slide, 0.005);
    EXPECT_LT(max_tilt, 0.05);
    EXPECT_LT(std::abs(t0.base_pos_m.z() - height.back()), 0.01);
}

TEST(World, ContactForcesCarryTheWeightWithTheCopUnderTheFeet) {
    auto w = standingRobot();
    w->step(1000);
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    const int n = 500;
    std::array<Eigen::Vector3d, 2> cop{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (int i = 0; i < n; ++i) {
        w->step();
        const Truth t = w->truth();
        for (std::size_t k = 0; k < 2; ++k) {
            EXPECT_TRUE(t.feet[k].contact);
            f += t.feet[k].force_n / n;
            cop[k] += t.feet[k].cop_m / n;
        }
    }
    EXPECT_NEAR(f.z(), w->totalMass() * 9.81, 0.01 * w->totalMass() * 9.81);
    EXPECT_LT(f.head<2>().norm(), 0.5);
    const Truth t = w->truth();
    for (std::size_t k = 0; k < 2; ++k) {
        // CoP on the floor, inside the 0.21 x 0.13 sole (sole point is below the ankle; the box
        // centre is 0.01 m forward and 0.012 m outward of it).
        const Eigen::Vector3d local =
            t.feet[k].sole_quat.conjugate() * (cop[k] - t.feet[k].sole_pos_m);
        EXPECT_NEAR(cop[k].z(), 0.0, 1e-3);
        EXPECT_LT(std::abs(local.x() - 0.01), 0.105);
        EXPECT_LT(std::abs(local.y() - (k == 0 ? 0.012 : -0.012)), 0.065);
    }
    // Whole-body CoM above the support polygon.
    EXPECT_LT(std::abs(t.com_pos_m.x() - 0.5 * (cop[0].x() + cop[1].x())), 0.03);
}

TEST(World, PushChangesTheVelocityByImpulseOverMass) {
    WorldParams p = kidParams();
    p.gravity_m_s2.setZero();
    auto w = standingRobot(p);
    // Float free in zero gravity, away from the floor.
    w->holdTrunk(true, Eigen::Vector3d(0, 0, 2.0), Eigen::Vector3d::Zero());
    w->step(200);
    w->holdTrunk(false, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    w->step(10);
    const Truth before = w->truth();
    const Eigen::Vector3d force(30.0, -20.0, 0.0);
    const double duration = 0.05;
    // Through the whole-body CoM: mostly translation.
    const Eigen::Vector3d at = w->linkPose("trunk").inverse() * before.com_pos_m;
    w->applyPush("trunk", force, at, duration);
    w->step(50);
    w->step(100);
    const Truth after = w->truth();
    const Eigen::Vector3d expected = force * duration / w->totalMass();
    // Momentum is conserved exactly: the CoM velocity change is the impulse over the mass.
    EXPECT_LT((after.com_vel_m_s - before.com_vel_m_s - expected).norm(), 1e-3 * expected.norm())
        << (after.com_vel_m_s - before.com_vel_m_s).transpose() << " vs " << expected.transpose();
    // The trunk moves about as fast (the servos keep the body nearly rigid).
    EXPECT_LT((after.base_lin_vel_m_s - before.base_lin_vel_m_s - expected).norm(),
              0.15 * expected.norm());
    EXPECT_THROW(w->applyPush("no_such_link", force, Eigen::Vector3d::Zero(), 0.1), SimError);
}

TEST(World, LateralPushOnAStandingRobotTipsItOver) {
    auto w = standingRobot();
    w->step(500);
    w->applyPush("trunk", Eigen::Vector3d(0, 60.0, 0), Eigen::Vector3d(0, 0, 0.1), 0.2);
    w->step(2500);
    EXPECT_TRUE(w->truth().fallen);
    // A small one does not.
    auto w2 = standingRobot();
    w2->step(500);
    w2->applyPush("trunk", Eigen::Vector3d(0, 5.0, 0), Eigen::Vector3d(0, 0, 0.1), 0.1);
    w2->step(2500);
    EXPECT_FALSE(w2->truth().fallen);
}

TEST(World, SameInputsGiveBitIdenticalOutputs) {
    auto run = [](World& w) {
        std::vector<double> out;
        auto cmd = kidConfig().haltCommands();
        for (int i = 0; i < 1500; ++i) {
            cmd[2].position_rad = -0.25 + 0.1 * std::sin(i * 0.01);
            cmd[8].position_rad = -0.25 - 0.1 * std::sin(i * 0.01);
            w.setServoCommand(cmd);
            if (i == 300)
                w.applyPush("trunk", Eigen::Vector3d(15, 10, 0), Eigen::Vector3d::Zero(), 0.05);
            w.step();
            const Truth t = w.truth();
            const ImuReading imu = w.imu();
            for (int k = 0; k < 3; ++k) {
                out.push_back(t.base_pos_m[k]);
                out.push_back(t.com_vel_m_s[k]);
                out.push_back(t.feet[0].force_n[k]);
                out.push_back(t.feet[1].cop_m[k]);
                out.push_back(imu.gyro_rad_s[k]);
                out.push_back(imu.accel_m_s2[k]);
            }
            for (const auto& s : w.servos()) out.push_back(s.torque_nm);
        }
        return out;
    };
    World a(kidParams()), b(kidParams());
    const auto ra = run(a);
    const auto rb = run(b);
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t i = 0; i < ra.size(); ++i) ASSERT_EQ(ra[i], rb[i]) << "differs at " << i;
    // A reset robot behaves like a new one (the IMU noise stream differs, it carries on).
    WorldParams quiet = kidParams();
    quiet.imu = ImuParams::ideal();
    World c(quiet), d(quiet);
    c.step(200);
    c.reset(kidConfig().halt_positions_rad);
    const auto rc = run(c);
    const auto rd = run(d);
    for (std::size_t i = 0; i < rc.size(); ++i) ASSERT_EQ(rc[i], rd[i]) << "differs at " << i;
}

TEST(World, TerrainStepIsAFloorBoxAtTheGivenPlaceAndHeight) {
    auto w = standingRobot();
    w->setTerrain(0.015, 0.3, 0.0);
    EXPECT_DOUBLE_EQ(w->groundHeight(0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(w->groundHeight(0.29, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(w->groundHeight(0.31, -0.5), 0.015);
    // The robot still stands before the step...
    w->step(1000);
    Truth t = w->truth();
    EXPECT_FALSE(t.fallen);
    EXPECT_NEAR(t.feet[0].sole_pos_m.z(), 0.0, 1e-3);
    // ... and on top of it.
    w->reset(kidConfig().halt_positions_rad, Eigen::Vector3d(0.6, 0.0, 0.0));
    EXPECT_NEAR(w->truth().feet[0].sole_pos_m.z(), 0.015, 1e-6);
    w->step(1000);
    t = w->truth();
    EXPECT_FALSE(t.fallen);
    EXPECT_NEAR(t.feet[0].sole_pos_m.z(), 0.015, 1e-3);
    EXPECT_NEAR(t.feet[1].sole_pos_m.z(), 0.015, 1e-3);
    EXPECT_NEAR(t.ground_height_m, 0.015, 1e-12);
    EXPECT_TRUE(t.feet[0].contact && t.feet[1].contact);
    // A robot lowered onto the step edge touches it: with one foot on the step (left foot ahead
    // by a yaw of 90 deg puts the feet across the edge) the soles differ in height.
    w->reset(kidConfig().halt_positions_rad, Eigen::Vector3d(0.3, 0.0, M_PI / 2));
    w->step(300);
    t = w->truth();
    EXPECT_GT(std::abs(t.feet[0].sole_pos_m.z() - t.feet[1].sole_pos_m.z()), 0.005);
    // Slope: the floor rises by tan(slope) per metre.
    w->setTerrain(0.0, 0.0, 0.1);
    EXPECT_NEAR(w->groundHeight(1.0, 0.0), std::tan(0.1), 1e-12);
    w->reset(kidConfig().halt_positions_rad, Eigen::Vector3d(1.0, 0.0, 0.0));
    w->step(200);
    EXPECT_NEAR(w->truth().feet[0].sole_pos_m.z(), std::tan(0.1), 0.03);
    EXPECT_THROW(w->setTerrain(std::nan(""), 0, 0), SimError);
}

TEST(World, HeldTrunkFollowsTheHoldPoseAndFallsWhenReleased) {
    WorldParams p = kidParams();
    p.imu = ImuParams::ideal();
    auto w = standingRobot(p);
    const Eigen::Vector3d pos(0.1, -0.2, 1.0), rpy(0.3, -0.2, 0.1);
    w->holdTrunk(true, pos, rpy);
    EXPECT_TRUE(w->trunkHeld());
    w->step(1000);
    Truth t = w->truth();
    EXPECT_TRUE(t.trunk_held);
    EXPECT_LT((t.base_pos_m - pos).norm(), 1e-12);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
    EXPECT_LT(t.base_quat.angularDistance(q), 1e-12);
    EXPECT_LT(t.base_lin_vel_m_s.norm() + t.base_ang_vel_rad_s.norm(), 1e-12);
    // The joints are still simulated: servos hold the halt pose against gravity.
    EXPECT_NEAR(t.joint_pos_rad[3], 0.5, 0.05);
    // At rest the accelerometer reads gravity in the tilted frame, the gyro nothing.
    EXPECT_LT((w->imu().accel_m_s2 - t.imu_quat.conjugate() * Eigen::Vector3d(0, 0, 9.81)).norm(),
              1e-6);
    EXPECT_LT(w->imu().gyro_rad_s.norm(), 1e-12);
    // A scripted translation.
    w->holdTrunk(true, pos, rpy, Eigen::Vector3d(0.0, 0.0, 0.1));
    w->step(500);
    EXPECT_NEAR(w->truth().base_pos_m.z(), 1.05, 1e-9);
    // Released: it falls.
    w->holdTrunk(false, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    EXPECT_FALSE(w->trunkHeld());
    w->step(300);
    t = w->truth();
    EXPECT_LT(t.base_pos_m.z(), 1.05 - 0.3);
    EXPECT_LT(t.base_lin_vel_m_s.z(), -2.0);
}

TEST(World, BadArgumentsAreRejectedWithAReason) {
    auto w = standingRobot();
    EXPECT_THROW(w->setServoCommand(std::vector<ServoCommand>(3)), SimError);
    EXPECT_THROW(w->setServoCommand(0, ServoCommand{std::nan(""), 10.0, true}), SimError);
    EXPECT_THROW(w->setServoCommand(99, ServoCommand{}), SimError);
    EXPECT_THROW(w->reset(std::vector<double>(2, 0.0)), SimError);
    EXPECT_THROW(w->jointIndex("left_knee"), SimError);
    EXPECT_THROW(w->linkPose("left_hand"), SimError);
    EXPECT_THROW(w->setBatteryVoltage(-1.0), SimError);
    try {
        w->setServoCommand(std::vector<ServoCommand>(3));
    } catch (const SimError& e) {
        EXPECT_NE(std::string(e.what()).find("3 commands for 18 joints"), std::string::npos)
            << e.what();
    }
}

TEST(World, TimeAdvancesInFixedSteps) {
    auto w = standingRobot();
    const double t0 = w->time_s();
    w->step(250);
    EXPECT_EQ(w->stepCount(), 250);
    EXPECT_DOUBLE_EQ(w->time_s() - t0, 0.25);
    EXPECT_EQ(w->imu().seq, 250);
    EXPECT_DOUBLE_EQ(w->imu().time_s, 0.25);
}
