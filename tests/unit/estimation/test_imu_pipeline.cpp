// The per-sample IMU pipeline: stored calibration applied (scale, mounting offset, bias at its
// temperature), the frame change, and the three calibrations run through it end to end on the
// simulated IMU (imu_sim.hpp) at the robots' 1 kHz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "imu_sim.hpp"
#include "stride/estimation/imu_calibration.hpp"
#include "stride/estimation/imu_pipeline.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/math/rotations.hpp"

namespace se = stride::estimation;
namespace sm = stride::math;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDt = 1e-3;
constexpr int64_t kDtUs = 1000;

// Feeds `duration_s` of the trajectory (trunk orientation and rate) to the pipeline; returns the
// calibration events.
struct Feeder {
    Feeder(se::ImuPipeline& p, st::ImuSim& i) : pipe(p), imu(i) {}
    se::ImuPipeline& pipe;
    st::ImuSim& imu;
    double temperature_c = 30.0;
    int64_t utime_us = 0;
    std::vector<se::ImuCalibrationEvent> events;

    void run(double duration_s, const st::EulerTrajectory& tr = {}) {
        const int n = static_cast<int>(std::lround(duration_s / kDt));
        for (int i = 0; i < n; ++i) {
            utime_us += kDtUs;
            const double t = 1e-6 * static_cast<double>(utime_us);
            const auto s = imu.sample(tr.orientation(t), tr.bodyRate(t), kDt);
            pipe.step({utime_us, s.gyro, s.acc, temperature_c}, false, events);
        }
    }
};

double tiltError(const Quaterniond& estimate, const Quaterniond& truth) {
    const auto a = sm::fusedFromQuat(estimate), b = sm::fusedFromQuat(truth);
    return std::hypot(a.fused_pitch - b.fused_pitch, a.fused_roll - b.fused_roll);
}

Quaterniond tilt(double pitch_rad, double roll_rad) {
    return sm::quatFromEuler({0.0, pitch_rad, roll_rad});
}

}  // namespace

TEST(ImuPipeline, StoredCalibrationGivesTheTrunkTiltOfAMisalignedScaledBiasedImu) {
    st::ImuModel m;
    m.imu_to_trunk = tilt(0.08, -0.05);
    m.gyro_gain = 0.95;
    m.gyro_bias_rad_s = Vector3d(0.01, -0.02, 0.005);
    const Quaterniond trunk = tilt(0.1, 0.05);
    st::EulerTrajectory still;
    still.pitch.to(0.0, 0.1);
    still.roll.to(0.0, 0.05);

    se::ImuCalibration c;
    c.scale.low_scale = c.scale.high_scale = 1.0 / 0.95;
    c.imu_to_trunk = m.imu_to_trunk;
    c.have_offset = true;
    c.gyro_bias_rad_s = m.gyro_bias_rad_s;
    c.have_bias = true;
    st::ImuSim imu(m, 1);
    se::ImuPipeline calibrated({}, c);
    Feeder f{calibrated, imu};
    f.run(10.0, still);
    const double err = tiltError(calibrated.attitude().orientation(), trunk);

    st::ImuSim imu2(m, 1);
    se::ImuPipeline nominal({}, se::ImuCalibration{});
    Feeder g{nominal, imu2};
    g.run(10.0, still);
    const double err_nominal = tiltError(nominal.attitude().orientation(), trunk);
    std::printf("trunk tilt error after 10 s: %.2e rad calibrated, %.3f rad nominal\n", err,
                err_nominal);
    EXPECT_LT(err, 6e-3);
    EXPECT_GT(err_nominal, 0.08);  // the mounting offset is what is missing
    // Reported as the simulator's truth: IMU frame, raw units.
    EXPECT_LT((calibrated.toImuRaw(calibrated.attitude().gyroBias()) - m.gyro_bias_rad_s).norm(),
              5e-3);
}

TEST(ImuPipeline, StoredBiasIsScaledAtTheTemperatureItWasMeasured) {
    se::ImuCalibration c;
    c.scale = {25.0, 0.9, 45.0, 1.1};
    c.imu_to_trunk = tilt(0.0, 0.3);
    c.gyro_bias_rad_s = Vector3d(0.01, 0.02, -0.03);
    c.have_bias = true;
    c.gyro_bias_temperature_c = 40.0;  // s = 1.05
    const se::ImuPipeline at40({}, c);
    const Vector3d expect40 = c.imu_to_trunk * (1.05 * c.gyro_bias_rad_s);
    EXPECT_LT((at40.attitude().gyroBias() - expect40).norm(), 1e-15);
    EXPECT_LT((at40.biasCalibrator().state().bias_rad_s - expect40).norm(), 1e-15);
    // Not recorded (older files): the scale halfway between the calibration temperatures.
    c.gyro_bias_temperature_c = std::nan("");
    const se::ImuPipeline unknown({}, c);
    EXPECT_LT((unknown.attitude().gyroBias() - c.imu_to_trunk * c.gyro_bias_rad_s).norm(), 1e-15);
}

TEST(ImuPipeline, FrameChangeKeepsTheImuOrientationBiasAndConvergence) {
    st::ImuModel m;
    m.gyro_bias_rad_s = Vector3d(0.01, 0.0, -0.01);
    st::ImuSim imu(m, 2);
    se::ImuPipeline pipe({}, se::ImuCalibration{});
    Feeder f{pipe, imu};
    st::EulerTrajectory sway;
    sway.pitch.sine(0.1, 0.5);
    sway.roll.sine(0.05, 0.7);
    f.run(8.0, sway);
    ASSERT_TRUE(pipe.attitude().converged());
    const Quaterniond old_offset = pipe.mountingOffset().imuToTrunk();
    const Quaterniond world_from_imu = pipe.attitude().orientation() * old_offset;
    const Quaterniond base_world_from_imu = pipe.baseline().orientation() * old_offset;
    const Vector3d bias_imu = old_offset.conjugate() * pipe.attitude().gyroBias();

    const Quaterniond new_offset = tilt(0.04, -0.02);
    pipe.changeImuToTrunk(new_offset);
    EXPECT_LT(sm::rotationAngleBetween(pipe.attitude().orientation() * new_offset, world_from_imu),
              1e-12);
    EXPECT_LT(
        sm::rotationAngleBetween(pipe.baseline().orientation() * new_offset, base_world_from_imu),
        1e-12);
    EXPECT_LT((new_offset.conjugate() * pipe.attitude().gyroBias() - bias_imu).norm(), 1e-15);
    EXPECT_TRUE(pipe.attitude().converged());  // no restart of quick learning
    EXPECT_LT(sm::rotationAngleBetween(pipe.mountingOffset().imuToTrunk(), new_offset), 1e-15);
}

TEST(ImuPipeline, OrientationOffsetCalibrationFindsTheMountingAndTheEstimateFollows) {
    st::ImuModel m;
    m.imu_to_trunk = tilt(0.05, -0.03);
    st::ImuSim imu(m, 3);
    se::ImuPipeline pipe({}, se::ImuCalibration{});
    Feeder f{pipe, imu};
    f.run(2.0);  // upright trunk, still
    EXPECT_GT(tiltError(pipe.attitude().orientation(), Quaterniond::Identity()), 0.04);
    ASSERT_EQ(pipe.startCalibration(se::ImuCalibrationKind::kOrientationOffset, 2.0), "");
    EXPECT_EQ(pipe.runningCalibration(), se::ImuCalibrationKind::kOrientationOffset);
    f.run(2.5);
    ASSERT_EQ(f.events.size(), 1u);
    EXPECT_TRUE(f.events[0].ok) << f.events[0].message;
    EXPECT_EQ(f.events[0].kind, se::ImuCalibrationKind::kOrientationOffset);
    EXPECT_EQ(pipe.runningCalibration(), se::ImuCalibrationKind::kNone);
    ASSERT_TRUE(pipe.calibration().have_offset);
    EXPECT_LT(sm::rotationAngleBetween(pipe.calibration().imu_to_trunk, m.imu_to_trunk), 2e-3);
    f.run(1.0);
    const double err = tiltError(pipe.attitude().orientation(), Quaterniond::Identity());
    std::printf("offset calibration: %s; trunk tilt error 1 s later %.2e rad\n",
                f.events[0].message.c_str(), err);
    EXPECT_LT(err, 6e-3);
}

TEST(ImuPipeline, GyroBiasCalibrationStoresTheRawImuFrameBiasThatReadsBackTheSame) {
    st::ImuModel m;
    m.imu_to_trunk = tilt(0.0, 0.2);
    m.gyro_bias_rad_s = Vector3d(0.012, -0.007, 0.004);
    m.gyro_noise_density_rad_s_sqrt_hz = 1e-3;
    se::ImuCalibration c;
    c.scale = {25.0, 0.9, 45.0, 1.1};  // s = 1.0 at 35 C
    c.imu_to_trunk = m.imu_to_trunk;
    c.have_offset = true;
    m.gyro_gain = 1.0 / 0.95;  // true scale 0.95 at 30 C
    st::ImuSim imu(m, 4);
    se::ImuPipeline pipe({}, c);
    Feeder f{pipe, imu};
    ASSERT_EQ(pipe.startCalibration(se::ImuCalibrationKind::kGyroBias, 6.0), "");
    f.run(6.5);
    ASSERT_EQ(f.events.size(), 1u);
    EXPECT_TRUE(f.events[0].ok) << f.events[0].message;
    const auto& stored = pipe.calibration();
    ASSERT_TRUE(stored.have_bias);
    EXPECT_EQ(stored.gyro_bias_temperature_c, 30.0);
    EXPECT_LT((stored.gyro_bias_rad_s - m.gyro_bias_rad_s).norm(), 2e-3);
    // Through the file into a new pipeline: the same bias in the pipeline's frame and scale.
    const auto reread = se::parseImuCalibration(
        stride::common::Config::fromString(se::formatImuCalibration(stored, "test")),
        Quaterniond::Identity());
    const se::ImuPipeline restarted({}, reread);
    EXPECT_LT(
        (restarted.attitude().gyroBias() - c.imu_to_trunk * (0.95 * stored.gyro_bias_rad_s)).norm(),
        1e-15);
    // ... which is the estimate the calibration ended with (0.5 s of further rest since).
    EXPECT_LT((restarted.attitude().gyroBias() - pipe.biasCalibrator().state().bias_rad_s).norm(),
              2e-4);
}

TEST(ImuPipeline, GyroScaleCalibrationTakesTheNewScaleIntoUse) {
    st::ImuModel m;
    m.gyro_gain = 0.97;  // raw reads 3 % slow: true scale 1 / 0.97
    st::ImuSim imu(m, 5);
    se::ImuPipeline pipe({}, se::ImuCalibration{});
    Feeder f{pipe, imu};
    f.temperature_c = 22.0;
    f.run(3.0);
    ASSERT_EQ(
        pipe.startCalibration(se::ImuCalibrationKind::kGyroScaleLow, 12.0, -4 * std::numbers::pi),
        "");
    st::EulerTrajectory turn;  // two turns about the vertical, then 3/4 of a turn to check
    turn.yaw.to(4.0, 0.0)
        .to(12.0, 4 * std::numbers::pi)
        .to(17.0, 4 * std::numbers::pi)
        .to(21.0, 5.5 * std::numbers::pi);
    f.run(12.5, turn);
    ASSERT_EQ(f.events.size(), 1u);
    ASSERT_TRUE(f.events[0].ok) << f.events[0].message;
    EXPECT_EQ(f.events[0].kind, se::ImuCalibrationKind::kGyroScaleLow);
    const auto& sc = pipe.calibration().scale;
    std::printf("%s\n", f.events[0].message.c_str());
    EXPECT_NEAR(sc.low_scale, 1.0 / 0.97, 3e-3);
    EXPECT_EQ(sc.low_temperature_c, 22.0);
    EXPECT_EQ(sc.high_scale, 1.0);
    // In use from the next sample on: a turn of 1.5 pi is now integrated to within 0.2 % (3 % off
    // before, 0.14 rad).
    f.run(1.0, turn);
    const double yaw0 = pipe.attitude().fusedAngles().fused_yaw;
    f.run(5.5, turn);
    const double yaw1 = pipe.attitude().fusedAngles().fused_yaw;
    const double err = sm::wrapAngle(yaw1 - yaw0 - 1.5 * std::numbers::pi);
    std::printf("turn of 1.5 pi after the calibration: error %.4f rad\n", err);
    EXPECT_LT(std::abs(err), 0.01);
}

TEST(ImuPipeline, BadCalibrationCommandsAreRefusedAndChangeNothing) {
    se::ImuPipeline pipe({}, se::ImuCalibration{});
    EXPECT_NE(pipe.startCalibration(se::ImuCalibrationKind::kOrientationOffset, 0.1), "");
    EXPECT_NE(pipe.startCalibration(se::ImuCalibrationKind::kGyroBias, -1.0), "");
    EXPECT_NE(pipe.startCalibration(se::ImuCalibrationKind::kGyroScaleHigh, 10.0, 0.0), "");
    EXPECT_NE(pipe.startCalibration(se::ImuCalibrationKind::kNone, 10.0), "");
    EXPECT_EQ(pipe.runningCalibration(), se::ImuCalibrationKind::kNone);
    se::ImuPipelineParams p;
    p.bias_calibration.apply_after_averaged_s = -1.0;
    EXPECT_THROW(se::ImuPipeline(p, se::ImuCalibration{}), std::invalid_argument);
}
