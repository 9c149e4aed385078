// Gyro scale model (saturated linear interpolation in temperature) and the gyro scale calibration
// (turn the robot through a known angle while the attitude estimator runs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "imu_sim.hpp"
#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/estimation/gyro_scale_calibration.hpp"

namespace se = stride::estimation;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDt = 1.0 / 500.0;

// Upright robot (with some wobble) turned by `turn_rad` between t_start and t_start + t_turn,
// and optionally back again over the same time.
st::EulerTrajectory turning(double turn_rad, double t_start, double t_turn, bool and_back) {
    st::EulerTrajectory tr;
    tr.yaw.to(0, 0).to(t_start, 0).to(t_start + t_turn, turn_rad);
    if (and_back) tr.yaw.to(t_start + 2 * t_turn, 0.0);
    tr.pitch.sine(0.05, 0.7).sine(0.02, 1.9, 1.0);
    tr.roll.sine(0.04, 0.5, 0.4).sine(0.02, 1.3);
    return tr;
}

struct CalibRun {
    se::GyroScaleCalibrationResult result;
    int results = 0;
};

// Runs estimator + calibrator over the trajectory. The calibration starts at t_cal and lasts
// duration_s. Gyro samples are scaled by `model` at `temperature_c` and have `bias_sub`
// subtracted (e.g. from the bias auto-calibration).
CalibRun runCalibration(const st::EulerTrajectory& tr, st::ImuSim& imu, double t_end, double t_cal,
                        double duration_s, double reference_rad, const se::GyroScaleModel& model,
                        double temperature_c, const Vector3d& bias_sub = Vector3d::Zero()) {
    se::AttitudeEstimator est;
    est.reset(tr.orientation(0));
    se::GyroScaleCalibrator cal;
    CalibRun run;
    double t = 0.0;
    while (t < t_end) {
        t += kDt;
        const st::ImuSample s = imu.sample(tr.orientation(t), tr.bodyRate(t), kDt);
        const double scale = model.scale(temperature_c);
        est.update(kDt, scale * s.gyro - bias_sub, s.acc);
        if (!cal.active() && run.results == 0 && t >= t_cal) cal.start(reference_rad, duration_s);
        if (auto r = cal.addSample(kDt, est.orientation(), scale, temperature_c)) {
            run.result = *r;
            ++run.results;
        }
    }
    return run;
}

// A calibration must remove at least 90 % of the scale error the gyro was given: the corrected
// gain s * g within a tenth of |g - 1| of 1. (A fixed 1 % bound let a calibration that did nothing
// pass for any gain within 1 %.)
constexpr double kResidualFraction = 0.1;
double tolerance(double injected_gain) {
    return kResidualFraction * std::abs(injected_gain - 1.0);
}

}  // namespace

TEST(GyroScaleModel, SaturatedLinearInterpolation) {
    se::GyroScaleModelParams p;
    p.low_temperature_c = 20.0;
    p.low_scale = 0.98;
    p.high_temperature_c = 50.0;
    p.high_scale = 1.04;
    const se::GyroScaleModel m(p);
    EXPECT_DOUBLE_EQ(m.scale(-10.0), 0.98);
    EXPECT_DOUBLE_EQ(m.scale(20.0), 0.98);
    EXPECT_NEAR(m.scale(35.0), 1.01, 1e-15);
    EXPECT_NEAR(m.scale(27.5), 0.995, 1e-15);
    EXPECT_DOUBLE_EQ(m.scale(50.0), 1.04);
    EXPECT_DOUBLE_EQ(m.scale(90.0), 1.04);
    EXPECT_NEAR(m.scale(std::nan("")), 1.01, 1e-15);
    EXPECT_LT((m.apply(Vector3d(1, -2, 3), 50.0) - Vector3d(1.04, -2.08, 3.12)).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(se::GyroScaleModel{}.scale(30.0), 1.0);  // defaults: identity
}

TEST(GyroScaleModel, RejectsBadParams) {
    se::GyroScaleModelParams p;
    p.high_temperature_c = p.low_temperature_c;
    EXPECT_THROW(se::GyroScaleModel{p}, std::invalid_argument);
    p = {};
    p.low_scale = 0.0;
    EXPECT_THROW(se::GyroScaleModel{p}, std::invalid_argument);
}

TEST(GyroScaleCalibration, ThereAndBackRecoversScaleDespiteBias) {
    // Sensor reads 5 % high and has a 0.02 rad/s bias; 4 turns out and 4 turns back in equal
    // times (the "unbiased way"): the residual vertical bias cancels.
    st::ImuModel m;
    m.gyro_gain = 1.05;
    m.gyro_bias_rad_s = Vector3d(0.02, -0.01, 0.02);
    st::ImuSim imu(m, 11);
    const double turn = 4 * 2 * std::numbers::pi;
    const st::EulerTrajectory tr = turning(turn, 5.0, 10.0, true);
    const CalibRun run =
        runCalibration(tr, imu, 27.0, 4.0, 22.0, 2 * turn, se::GyroScaleModel{}, 30.0);
    ASSERT_EQ(run.results, 1);
    const se::GyroScaleCalibrationResult& r = run.result;
    std::printf("there-and-back: %s; true scale %.5f, error %.3f %%\n", r.message.c_str(),
                1.0 / 1.05, 100.0 * (r.scale * 1.05 - 1.0));
    ASSERT_TRUE(r.valid) << r.message;
    EXPECT_NEAR(r.scale * 1.05, 1.0, tolerance(1.05));
    EXPECT_NEAR(r.temperature_c, 30.0, 1e-12);
    EXPECT_NEAR(r.duration_s, 22.0, 1e-6);
}

TEST(GyroScaleCalibration, OneWayTurnWithAutoCalibratedBias) {
    // One way only: the vertical bias would not cancel, so it is taken from the bias
    // auto-calibration over a rest period first (the full pipeline of §IV).
    st::ImuModel m;
    m.gyro_gain = 0.97;
    m.gyro_bias_rad_s = Vector3d(-0.015, 0.01, 0.02);
    st::ImuSim imu(m, 12);
    se::GyroBiasAutoCalibrator bias_cal(st::biasParams500Hz());
    for (int i = 0; i < 15 * 500; ++i) {
        const st::ImuSample s = imu.sample(Quaterniond::Identity(), Vector3d::Zero(), kDt);
        bias_cal.update(kDt, s.gyro, s.acc);
    }
    ASSERT_GT(bias_cal.state().confidence, 0.3);
    const double turn = 5 * 2 * std::numbers::pi;
    const st::EulerTrajectory tr = turning(turn, 5.0, 12.0, false);
    const CalibRun run = runCalibration(tr, imu, 21.0, 4.0, 15.0, turn, se::GyroScaleModel{}, 40.0,
                                        bias_cal.state().bias_rad_s);
    ASSERT_EQ(run.results, 1);
    std::printf("one-way: %s; true scale %.5f, error %.3f %%\n", run.result.message.c_str(),
                1.0 / 0.97, 100.0 * (run.result.scale * 0.97 - 1.0));
    ASSERT_TRUE(run.result.valid) << run.result.message;
    EXPECT_NEAR(run.result.scale * 0.97, 1.0, tolerance(0.97));
}

TEST(GyroScaleCalibration, LowAndHighTemperatureCalibrationsBuildTheModel) {
    // Gains 1.04 at 15 C and 1.01 at 55 C; calibrate at both with a partially right model
    // applied, build the model, check it at both ends and in the middle.
    se::GyroScaleModelParams current;
    current.low_temperature_c = 10.0;
    current.high_temperature_c = 60.0;
    // An earlier, wrong calibration, off at both ends by more than the sensor's own error at the
    // warm end (0.975 x 1.04 = 1.014, 0.975 x 1.01 = 0.985): returning the applied scale passes
    // neither check below.
    current.low_scale = current.high_scale = 0.975;
    const se::GyroScaleModel model_old(current);
    const double turn = 4 * 2 * std::numbers::pi;
    const st::EulerTrajectory tr = turning(turn, 5.0, 8.0, true);
    se::GyroScaleModelParams fitted;
    for (auto [temp, gain] : {std::pair{15.0, 1.04}, std::pair{55.0, 1.01}}) {
        st::ImuModel m;
        m.gyro_gain = gain;
        m.gyro_bias_rad_s = Vector3d(0.01, 0.01, -0.01);
        st::ImuSim imu(m, static_cast<std::uint64_t>(temp));
        const CalibRun run = runCalibration(tr, imu, 23.0, 4.0, 18.0, 2 * turn, model_old, temp);
        ASSERT_TRUE(run.result.valid) << run.result.message;
        std::printf("at %.0f C: gain %.2f, calibrated scale %.5f, error %.3f %%\n", temp, gain,
                    run.result.scale, 100.0 * (run.result.scale * gain - 1.0));
        EXPECT_NEAR(run.result.scale * gain, 1.0, tolerance(gain)) << temp;
        if (temp < 30.0) {
            fitted.low_temperature_c = run.result.temperature_c;
            fitted.low_scale = run.result.scale;
        } else {
            fitted.high_temperature_c = run.result.temperature_c;
            fitted.high_scale = run.result.scale;
        }
    }
    const se::GyroScaleModel model(fitted);
    EXPECT_NEAR(model.scale(0.0) * 1.04, 1.0, tolerance(1.04));
    EXPECT_NEAR(model.scale(80.0) * 1.01, 1.0, tolerance(1.01));
    // Halfway between the calibration temperatures the model is the mean of its ends, so its
    // error is at most the mean of theirs.
    EXPECT_NEAR(model.scale(35.0), 0.5 * (1 / 1.04 + 1 / 1.01),
                0.5 * (tolerance(1.04) / 1.04 + tolerance(1.01) / 1.01));
}

TEST(GyroScaleCalibration, InvalidRuns) {
    se::GyroScaleCalibrator cal;
    EXPECT_FALSE(cal.finish().valid);  // not started
    EXPECT_THROW(cal.start(0.0, 10.0), std::invalid_argument);
    EXPECT_THROW(cal.start(10.0, -1.0), std::invalid_argument);

    // Reference below one turn.
    cal.start(3.0, 1.0);
    for (int i = 0; i < 10; ++i) cal.addSample(kDt, Quaterniond::Identity(), 1.0, 25.0);
    se::GyroScaleCalibrationResult r = cal.finish();
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.message.find("min_reference_angle_rad"), std::string::npos) << r.message;

    // Robot did not turn.
    cal.start(10.0, 1.0);
    std::optional<se::GyroScaleCalibrationResult> res;
    for (int i = 0; i < 600 && !res; ++i)
        res = cal.addSample(kDt, Quaterniond::Identity(), 1.0, 25.0);
    ASSERT_TRUE(res.has_value());
    EXPECT_FALSE(res->valid);
    EXPECT_FALSE(cal.active());

    // Tilted robot: fused yaw not trustworthy.
    cal.start(10.0, 5.0);
    for (int i = 0; i < 100; ++i) {
        cal.addSample(kDt, Quaterniond(Eigen::AngleAxisd(0.8, Vector3d::UnitY())), 1.0, 25.0);
    }
    r = cal.finish();
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.message.find("tilted"), std::string::npos) << r.message;

    // Scale out of range: reference angle far from what was turned.
    cal.start(20.0, 5.0);
    for (int i = 0; i <= 1000; ++i) {
        cal.addSample(kDt, stride::math::quatFromYaw(i * 0.01), 1.0, 25.0);  // 10 rad turned
    }
    r = cal.finish();
    EXPECT_FALSE(r.valid);
    EXPECT_NEAR(r.measured_angle_rad, 10.0, 1e-9);
    EXPECT_NE(r.message.find("outside"), std::string::npos) << r.message;

    // Bad samples are ignored.
    cal.start(10.0, 5.0);
    EXPECT_FALSE(cal.addSample(std::nan(""), Quaterniond::Identity(), 1.0, 25.0).has_value());
    EXPECT_FALSE(cal.addSample(kDt, Quaterniond(std::nan(""), 0, 0, 0), 1.0, 25.0).has_value());
    EXPECT_EQ(cal.elapsedTime(), 0.0);
    cal.cancel();
    EXPECT_FALSE(cal.active());
}
