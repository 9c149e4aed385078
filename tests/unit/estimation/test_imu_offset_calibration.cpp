// IMU -> trunk orientation offset calibration from a static pose of known trunk orientation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "imu_sim.hpp"
#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/imu_offset_calibration.hpp"
#include "stride/math/fused_angles.hpp"

namespace se = stride::estimation;
namespace sm = stride::math;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 1.0 / 500.0;

double angleBetween(const Vector3d& a, const Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Runs the calibration on a robot standing still with trunk orientation `trunk`.
std::optional<se::ImuOffsetCalibrationResult> calibrate(st::ImuSim& imu, const Quaterniond& trunk,
                                                        double duration_s,
                                                        const Quaterniond& known_trunk) {
    se::ImuOffsetCalibrator cal;
    cal.start(duration_s, known_trunk);
    for (int i = 0; i < 100000; ++i) {
        const st::ImuSample s = imu.sample(trunk, Vector3d::Zero(), kDt);
        if (auto r = cal.addSample(kDt, s.gyro, s.acc)) return r;
    }
    return std::nullopt;
}

}  // namespace

TEST(ImuOffsetCalibration, RecoversPitchRollOffsetStandingUpright) {
    st::ImuModel m;
    m.imu_to_trunk = sm::quatFromFused({0.0, 3.0 * kDeg, -2.0 * kDeg, true});
    m.gyro_bias_rad_s = Vector3d(0.02, -0.02, 0.01);
    st::ImuSim imu(m, 21);
    const auto r = calibrate(imu, sm::quatFromYaw(0.7), 2.0, Quaterniond::Identity());
    ASSERT_TRUE(r.has_value());
    ASSERT_TRUE(r->valid) << r->message;
    const double err = sm::rotationAngleBetween(r->imu_to_trunk, m.imu_to_trunk);
    std::printf("%s; error %.4f deg\n", r->message.c_str(), err / kDeg);
    EXPECT_LT(err, 0.2 * kDeg);
    EXPECT_NEAR(r->offset_pitch_rad, 3.0 * kDeg, 0.2 * kDeg);
    EXPECT_NEAR(r->offset_roll_rad, -2.0 * kDeg, 0.2 * kDeg);
    EXPECT_NEAR(sm::fusedYawOfQuat(r->imu_to_trunk), 0.0, 1e-12);
    EXPECT_EQ(r->samples, 1000u);
}

TEST(ImuOffsetCalibration, YawOffsetIsNotObservableTiltPartIs) {
    // Mounting with 10 deg yaw: gravity cannot see it. The result has zero yaw and the same
    // observable part: the trunk vertical in IMU coordinates.
    st::ImuModel m;
    m.imu_to_trunk = sm::quatFromFused({10.0 * kDeg, -4.0 * kDeg, 2.5 * kDeg, true});
    st::ImuSim imu(m, 22);
    const auto r = calibrate(imu, Quaterniond::Identity(), 2.0, Quaterniond::Identity());
    ASSERT_TRUE(r.has_value() && r->valid);
    const Vector3d up_true = m.imu_to_trunk.conjugate() * Vector3d::UnitZ();
    const Vector3d up_est = r->imu_to_trunk.conjugate() * Vector3d::UnitZ();
    EXPECT_LT(angleBetween(up_est, up_true), 0.2 * kDeg);
    EXPECT_NEAR(sm::fusedYawOfQuat(r->imu_to_trunk), 0.0, 1e-12);
    EXPECT_NEAR(sm::rotationAngleBetween(r->imu_to_trunk, m.imu_to_trunk), 10.0 * kDeg, 0.3 * kDeg);
}

TEST(ImuOffsetCalibration, KnownTiltedStandingPose) {
    // The standing pose leans the trunk 6 deg forward (known from kinematics).
    st::ImuModel m;
    m.imu_to_trunk = sm::quatFromFused({0.0, -2.0 * kDeg, 3.0 * kDeg, true});
    st::ImuSim imu(m, 23);
    const Quaterniond trunk = sm::quatFromFused({0.4, 6.0 * kDeg, 0.0, true});
    const auto r = calibrate(imu, trunk, 3.0, trunk);
    ASSERT_TRUE(r.has_value() && r->valid) << (r ? r->message : "none");
    const Vector3d z_trunk = trunk.conjugate() * Vector3d::UnitZ();
    EXPECT_LT(
        angleBetween(r->imu_to_trunk.conjugate() * z_trunk, m.imu_to_trunk.conjugate() * z_trunk),
        0.2 * kDeg);
    EXPECT_LT(sm::rotationAngleBetween(r->imu_to_trunk, m.imu_to_trunk), 0.2 * kDeg);
}

TEST(ImuOffsetCalibration, AppliedOffsetGivesTrunkOrientation) {
    st::ImuModel m;
    m.imu_to_trunk = sm::quatFromFused({0.0, 4.0 * kDeg, 3.0 * kDeg, true});
    st::ImuSim imu(m, 24);
    const auto r = calibrate(imu, Quaterniond::Identity(), 2.0, Quaterniond::Identity());
    ASSERT_TRUE(r.has_value() && r->valid);
    const se::ImuMountingOffset offset(r->imu_to_trunk);
    // Trunk leaning, estimator on rotated samples: trunk fused angles come out right; without the
    // offset they would be off by the mounting error.
    const Quaterniond trunk = sm::quatFromFused({0.3, 0.1, -0.15, true});
    se::AttitudeEstimator est, raw;
    for (int i = 0; i < 20 * 500; ++i) {
        const st::ImuSample s = imu.sample(trunk, Vector3d::Zero(), kDt);
        est.update(kDt, offset.toTrunk(s.gyro), offset.toTrunk(s.acc));
        raw.update(kDt, s.gyro, s.acc);
    }
    const sm::FusedAngles f = est.fusedAngles(), g = sm::fusedFromQuat(trunk);
    EXPECT_NEAR(f.fused_pitch, g.fused_pitch, 0.2 * kDeg);
    EXPECT_NEAR(f.fused_roll, g.fused_roll, 0.2 * kDeg);
    const sm::FusedAngles fr = sm::fusedFromQuat(offset.trunkOrientation(raw.orientation()));
    EXPECT_NEAR(fr.fused_pitch, g.fused_pitch, 0.2 * kDeg);
    EXPECT_NEAR(fr.fused_roll, g.fused_roll, 0.2 * kDeg);
    EXPECT_GT(std::fabs(raw.fusedAngles().fused_pitch - g.fused_pitch), 2.0 * kDeg);
}

TEST(ImuOffsetCalibration, RejectsMotionWrongGravityAndShortRuns) {
    se::ImuOffsetCalibrator cal;
    EXPECT_FALSE(cal.finish().valid);
    EXPECT_THROW(cal.start(0.5), std::invalid_argument);  // below min_duration_s
    EXPECT_THROW(cal.start(2.0, Quaterniond(0, 0, 0, 0)), std::invalid_argument);

    // Robot rocking during the calibration.
    {
        st::ImuSim imu(st::ImuModel{}, 25);
        cal.start(2.0);
        std::optional<se::ImuOffsetCalibrationResult> r;
        for (int i = 0; !r; ++i) {
            const double t = i * kDt;
            const Quaterniond q = sm::quatFromFused({0, 0.1 * std::sin(6 * t), 0, true});
            r = cal.addSample(kDt, imu.sample(q, Vector3d(0, 0.6 * std::cos(6 * t), 0), kDt).gyro,
                              imu.sample(q, Vector3d::Zero(), kDt).acc);
        }
        EXPECT_FALSE(r->valid);
        EXPECT_NE(r->message.find("moved"), std::string::npos) << r->message;
    }
    // Accelerometer reading half of g.
    {
        st::ImuModel m;
        m.gravity_m_s2 = 4.9;
        st::ImuSim imu(m, 26);
        const auto r = calibrate(imu, Quaterniond::Identity(), 2.0, Quaterniond::Identity());
        ASSERT_TRUE(r.has_value());
        EXPECT_FALSE(r->valid);
        EXPECT_NE(r->message.find("gravity"), std::string::npos) << r->message;
    }
    // Turning robot.
    {
        st::ImuModel m;
        m.gyro_bias_rad_s = Vector3d(0, 0, 0.3);
        st::ImuSim imu(m, 27);
        const auto r = calibrate(imu, Quaterniond::Identity(), 2.0, Quaterniond::Identity());
        ASSERT_TRUE(r.has_value());
        EXPECT_FALSE(r->valid);
        EXPECT_NE(r->message.find("turned"), std::string::npos) << r->message;
    }
    // Stopped early.
    cal.start(2.0);
    for (int i = 0; i < 100; ++i) cal.addSample(kDt, Vector3d::Zero(), Vector3d(0, 0, 9.8));
    EXPECT_FALSE(cal.finish().valid);
    // Non-finite samples are ignored.
    cal.start(2.0);
    EXPECT_FALSE(cal.addSample(kDt, Vector3d::Zero(), Vector3d(std::nan(""), 0, 9.8)).has_value());
    cal.cancel();
    EXPECT_FALSE(cal.active());
}
