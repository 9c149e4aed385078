// IMU model statistics (noise, bias, drift, scale vs temperature) and the IMU in the world
// (gravity and mounting offset at rest, scripted rotation).
#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "stride/sim/imu_model.hpp"

#include <cmath>

using namespace stride::sim;
using stride::sim::test::kidParams;

namespace {

struct Stats {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Vector3d std = Eigen::Vector3d::Zero();
};

template <typename F>
Stats stats(int n, F&& sample) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d x = sample();
        s += x;
        s2 += x.cwiseProduct(x);
    }
    Stats st;
    st.mean = s / n;
    st.std = (s2 / n - st.mean.cwiseProduct(st.mean)).cwiseSqrt();
    return st;
}

}  // namespace

TEST(Rng, NormalHasUnitVarianceAndIsReproducible) {
    Rng a(7), b(7), c(8);
    double s = 0, s2 = 0;
    bool differs = false;
    for (int i = 0; i < 200000; ++i) {
        const double x = a.normal();
        EXPECT_EQ(x, b.normal());
        differs = differs || (x != c.normal());
        s += x;
        s2 += x * x;
    }
    EXPECT_NEAR(s / 200000, 0.0, 0.01);
    EXPECT_NEAR(s2 / 200000, 1.0, 0.01);
    EXPECT_TRUE(differs);
}

TEST(ImuModel, NoiseStdFollowsTheDensityAndTheMeanIsTheBias) {
    ImuParams p = ImuParams::ideal();
    p.gyro_noise_density_rad_s_sqrt_hz = 2e-4;
    p.accel_noise_density_m_s2_sqrt_hz = 4e-3;
    p.gyro_bias_rad_s = Eigen::Vector3d(0.01, -0.02, 0.03);
    p.accel_bias_m_s2 = Eigen::Vector3d(0.1, 0.0, -0.2);
    ImuModel imu(p, 3);
    const double dt = 0.001;
    const Eigen::Vector3d omega(0.5, 0.0, -0.25), f(0.0, 0.0, 9.81);
    std::vector<ImuReading> r;
    for (int i = 0; i < 50000; ++i) r.push_back(imu.sample(omega, f, i * dt, dt));
    std::size_t k = 0;
    const Stats g = stats(50000, [&] { return r[k++].gyro_rad_s; });
    k = 0;
    const Stats a = stats(50000, [&] { return r[k++].accel_m_s2; });
    const double g_std = 2e-4 * std::sqrt(1000.0), a_std = 4e-3 * std::sqrt(1000.0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(g.std[i], g_std, 0.03 * g_std);
        EXPECT_NEAR(a.std[i], a_std, 0.03 * a_std);
        EXPECT_NEAR(g.mean[i], omega[i] + p.gyro_bias_rad_s[i], 4 * g_std / std::sqrt(50000.0));
        EXPECT_NEAR(a.mean[i], f[i] + p.accel_bias_m_s2[i], 4 * a_std / std::sqrt(50000.0));
    }
    EXPECT_EQ(r.back().seq, 50000);
}

TEST(ImuModel, BiasRandomWalkGrowsWithTheSquareRootOfTime) {
    ImuParams p = ImuParams::ideal();
    p.gyro_bias_random_walk_rad_s_sqrt_s = 1e-3;
    double s2 = 0.0;
    const int runs = 300;
    for (int run = 0; run < runs; ++run) {
        ImuModel imu(p, 100 + static_cast<std::uint64_t>(run));
        for (int i = 0; i < 4000; ++i)
            imu.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, 0.001);
        s2 += imu.gyroBias().squaredNorm() / 3.0;
    }
    // After 4 s: std = 1e-3 * sqrt(4) = 2e-3 rad/s per axis.
    EXPECT_NEAR(std::sqrt(s2 / runs), 2e-3, 0.15 * 2e-3);
}

TEST(ImuModel, GyroScaleIsLinearInTemperatureAndSaturated) {
    ImuParams p = ImuParams::ideal();
    p.gyro_scale_temperature_low_c = 20.0;
    p.gyro_scale_temperature_high_c = 60.0;
    p.gyro_scale_low = Eigen::Vector3d(0.98, 1.00, 1.02);
    p.gyro_scale_high = Eigen::Vector3d(1.02, 1.01, 0.98);
    EXPECT_TRUE(ImuModel::scaleAtTemperature(p, 40.0).isApprox(Eigen::Vector3d(1.00, 1.005, 1.00)));
    EXPECT_TRUE(ImuModel::scaleAtTemperature(p, 0.0).isApprox(p.gyro_scale_low));
    EXPECT_TRUE(ImuModel::scaleAtTemperature(p, 80.0).isApprox(p.gyro_scale_high));

    p.temperature_initial_c = 20.0;
    p.temperature_final_c = 60.0;
    p.temperature_time_constant_s = 10.0;
    ImuModel imu(p, 1);
    const Eigen::Vector3d omega(1.0, -2.0, 0.5);
    ImuReading r;
    for (int i = 0; i < 10000; ++i)
        r = imu.sample(omega, Eigen::Vector3d::Zero(), i * 0.001, 0.001);
    // After one time constant: 20 + 40 * (1 - 1/e).
    const double t_expected = 20.0 + 40.0 * (1.0 - std::exp(-1.0));
    EXPECT_NEAR(r.temperature_c, t_expected, 1e-6);
    EXPECT_TRUE(r.gyro_rad_s.isApprox(
        ImuModel::scaleAtTemperature(p, t_expected).cwiseProduct(omega), 1e-9));

    imu.setTemperature(30.0);
    imu.setGyroBias(Eigen::Vector3d(0.1, 0, 0));
    r = imu.sample(omega, Eigen::Vector3d::Zero(), 0.0, 0.001);
    EXPECT_DOUBLE_EQ(r.temperature_c, 30.0);
    EXPECT_TRUE(r.gyro_rad_s.isApprox(ImuModel::scaleAtTemperature(p, 30.0).cwiseProduct(omega) +
                                      Eigen::Vector3d(0.1, 0, 0)));
    imu.setGyroScaleOverride(Eigen::Vector3d(2, 2, 2));
    EXPECT_TRUE(imu.sample(omega, Eigen::Vector3d::Zero(), 0, 0.001)
                    .gyro_rad_s.isApprox(2 * omega + Eigen::Vector3d(0.1, 0, 0)));
}

TEST(ImuInWorld, AtRestTheAccelerometerSeesGravityThroughTheMountingOffset) {
    WorldParams p = kidParams();
    p.imu = ImuParams::ideal();
    p.imu.mount_offset_rpy_rad = Eigen::Vector3d(0.03, -0.05, 0.2);
    p.imu.accel_noise_density_m_s2_sqrt_hz = 4e-3;
    World w(p);
    w.setServoCommand(stride::sim::test::kidConfig().haltCommands());
    w.step(1000);  // settle
    Eigen::Vector3d acc = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        w.step();
        acc += w.imu().accel_m_s2 / n;
        gyro += w.imu().gyro_rad_s / n;
    }
    const Truth t = w.truth();
    const Eigen::Vector3d expected = t.imu_quat.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    EXPECT_LT((acc - expected).norm(), 0.01) << acc.transpose() << " vs " << expected.transpose();
    // The misalignment is visible: gravity in the sensor frame is turned by the offset's roll and
    // pitch (0.058 rad) against gravity in the trunk frame.
    const Eigen::Vector3d in_trunk = t.base_quat.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    EXPECT_NEAR((acc - in_trunk).norm(), 9.81 * std::hypot(0.03, 0.05), 0.05);
    EXPECT_LT(gyro.norm(), 1e-3);
    // IMU frame = trunk frame rotated by the mounting offset (trunk upright to a few mrad).
    const Eigen::Quaterniond offset(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()));
    EXPECT_LT(t.imu_quat.angularDistance(t.base_quat * offset), 1e-9);
}

TEST(ImuInWorld, ScriptedRotationOfTheHeldTrunkIsWhatTheGyroMeasures) {
    WorldParams p = kidParams();
    p.imu = ImuParams::ideal();
    p.imu.gyro_bias_rad_s = Eigen::Vector3d(0.01, 0.0, 0.0);
    p.imu.temperature_initial_c = p.imu.temperature_final_c = 50.0;
    p.imu.gyro_scale_high = Eigen::Vector3d(1.05, 1.05, 1.05);
    World w(p);
    w.setServoCommand(stride::sim::test::kidConfig().haltCommands());
    const Eigen::Vector3d omega(0.0, 0.4, 0.0);  // pitching forward at 0.4 rad/s (world)
    w.holdTrunk(true, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                omega);
    double integrated = 0.0;
    for (int i = 0; i < 1000; ++i) {
        w.step();
        const ImuReading r = w.imu();
        integrated += (r.gyro_rad_s.y() - 0.0) * w.timeStep_s();
        EXPECT_NEAR(r.gyro_rad_s.x(), 0.01, 1e-9);
        // Specific force: gravity seen from the tilting sensor plus the tiny centripetal term.
        const Eigen::Vector3d g_sensor =
            w.truth().imu_quat.conjugate() * Eigen::Vector3d(0, 0, 9.81);
        if (i > 0) {
            EXPECT_LT((r.accel_m_s2 - g_sensor).norm(), 0.02) << i;
        }
    }
    EXPECT_NEAR(integrated, 1.05 * 0.4, 1e-9);  // scale 1.05 at 50 C
    const Truth t = w.truth();
    EXPECT_NEAR(t.gyro_scale.y(), 1.05, 1e-12);
    EXPECT_LT(t.base_quat.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()))),
              1e-9);
}

TEST(ImuInWorld, MovingTheHeldTrunkArrivesAtThePoseAndTheGyroSeesTheTurn) {
    WorldParams p = kidParams();
    p.imu = ImuParams::ideal();
    World w(p);
    w.setServoCommand(stride::sim::test::kidConfig().haltCommands());
    w.holdTrunk(true, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero());
    w.step();
    // 0.3 rad of yaw and 0.2 rad of pitch, 0.1 m up, over 0.5 s (500 steps).
    const Eigen::Vector3d pos(0.0, 0.0, 1.1), rpy(0.0, 0.2, 0.3);
    w.moveHeldTrunk(pos, rpy, 0.5);
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < 500; ++i) {
        w.step();
        gyro_sum += w.imu().gyro_rad_s * w.timeStep_s();
    }
    const Truth t = w.truth();
    const Eigen::Quaterniond target(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
    EXPECT_LT((t.base_pos_m - pos).norm(), 1e-6);
    EXPECT_LT(t.base_quat.angularDistance(target), 1e-6);
    // A constant-rate turn about one world axis: the gyro integrates to the whole angle.
    EXPECT_NEAR(gyro_sum.norm(), Eigen::AngleAxisd(target).angle(), 5e-3);
    EXPECT_THROW(w.moveHeldTrunk(pos, rpy, 0.0), SimError);
    EXPECT_THROW(w.moveHeldTrunk(pos, rpy, std::nan("")), SimError);
}
