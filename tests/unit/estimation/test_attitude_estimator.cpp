// Attitude estimator (Mahony passive complementary filter) and the plain complementary filter
// baseline, on synthetic IMU data with consumer-MEMS noise (seeded).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "imu_sim.hpp"
#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/complementary_filter.hpp"
#include "stride/math/fused_angles.hpp"

namespace se = stride::estimation;
namespace sm = stride::math;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 1.0 / 500.0;

// Scripted tilts up to 0.4 rad (smooth moves and holds, sway on top) with slow turning.
st::EulerTrajectory scriptedTilts() {
    st::EulerTrajectory tr;
    // Pitch and roll are scripted so that the combined tilt stays within 0.4 rad.
    tr.pitch.to(0, 0)
        .to(4, 0)
        .to(6, 0.35)
        .to(9, 0.35)
        .to(11, 0)
        .to(13, -0.3)
        .to(16, -0.3)
        .to(18, 0)
        .to(22, 0.2)
        .to(26, 0.2)
        .to(30, -0.25)
        .to(33, -0.25)
        .to(36, 0)
        .to(40, 0.35)
        .to(44, 0)
        .to(56, 0)
        .to(58, 0.2)
        .to(60, -0.2)
        .to(62, 0.2)
        .to(64, -0.2)
        .to(66, 0)
        .sine(0.03, 1.2)
        .sine(0.005, 3.1, 0.3);
    tr.roll.to(0, 0)
        .to(18, 0)
        .to(22, 0.25)
        .to(26, 0.25)
        .to(30, -0.2)
        .to(33, -0.2)
        .to(36, 0)
        .to(44, 0)
        .to(46, 0.35)
        .to(49, 0.35)
        .to(52, -0.35)
        .to(54, -0.35)
        .to(56, 0)
        .to(59, -0.2)
        .to(61, 0.2)
        .to(63, -0.2)
        .to(65, 0.2)
        .to(67, 0)
        .sine(0.04, 0.9, 1.0)
        .sine(0.005, 2.3);
    tr.yaw.to(0, 0).to(10, 1.5).to(20, -1.0).to(35, 2.5).to(50, 0.5).to(70, -2.0).sine(0.1, 0.3);
    return tr;
}

struct ErrorStats {
    double rms_deg = 0.0;
    double max_deg = 0.0;
    int n = 0;
    double sq = 0.0;
    void add(const sm::FusedAngles& est, const sm::FusedAngles& truth) {
        const double ep = est.fused_pitch - truth.fused_pitch,
                     er = est.fused_roll - truth.fused_roll;
        sq += ep * ep + er * er;
        n += 2;
        max_deg = std::max({max_deg, std::fabs(ep) / kDeg, std::fabs(er) / kDeg});
        rms_deg = std::sqrt(sq / n) / kDeg;
    }
};

struct RunResult {
    ErrorStats est, cf;
    Vector3d bias_est = Vector3d::Zero();
    Vector3d up_body = Vector3d::UnitZ();  // world z in body coordinates at the end
    double bias_h_rms = 0.0;  // RMS of the horizontal part of the bias error after settle_s
    double max_tilt_rad = 0.0;
};

// Runs both filters over `duration_s`, from an initial estimate `initial_error` * truth, and
// collects fused pitch/roll errors after `settle_s`. `dt_jitter` > 0 draws each dt uniformly from
// kDt * [1 - jitter, 1 + jitter].
RunResult runScripted(const Vector3d& bias, const Quaterniond& initial_error, double duration_s,
                      double settle_s, double dt_jitter = 0.0, std::uint64_t seed = 42) {
    const st::EulerTrajectory tr = scriptedTilts();
    st::ImuModel model;
    model.gyro_bias_rad_s = bias;
    st::ImuSim imu(model, seed);
    std::mt19937_64 rng(seed + 1);
    std::uniform_real_distribution<double> jit(1.0 - dt_jitter, 1.0 + dt_jitter);

    se::AttitudeEstimator est;
    se::ComplementaryFilter cf;
    const Quaterniond q0 = initial_error * tr.orientation(0.0);
    est.reset(q0);
    cf.reset(q0);
    RunResult r;
    double bias_sq = 0.0;
    int bias_n = 0;
    double t = 0.0;
    while (t < duration_s) {
        const double dt = dt_jitter > 0.0 ? kDt * jit(rng) : kDt;
        t += dt;
        const Quaterniond q = tr.orientation(t);
        const st::ImuSample s = imu.sample(q, tr.bodyRate(t), dt);
        est.update(dt, s.gyro, s.acc);
        cf.update(dt, s.gyro, s.acc);
        const sm::FusedAngles truth = sm::fusedFromQuat(q);
        r.max_tilt_rad = std::max(r.max_tilt_rad, sm::tiltFromQuat(q).tilt_angle);
        if (t >= settle_s) {
            r.est.add(est.fusedAngles(), truth);
            r.cf.add(cf.fusedAngles(), truth);
            const Vector3d up = q.conjugate() * Vector3d::UnitZ();
            const Vector3d e = est.gyroBias() - bias;
            bias_sq += (e - e.dot(up) * up).squaredNorm();
            ++bias_n;
        }
    }
    r.bias_est = est.gyroBias();
    r.bias_h_rms = bias_n > 0 ? std::sqrt(bias_sq / bias_n) : 0.0;
    r.up_body = tr.orientation(t).conjugate() * Vector3d::UnitZ();
    return r;
}

}  // namespace

TEST(AttitudeEstimator, DefaultsAreTheReferenceGains) {
    const se::AttitudeEstimatorParams p;
    EXPECT_EQ(p.kp_per_s, 2.2);
    EXPECT_EQ(p.ti_s, 2.65);
    EXPECT_EQ(p.kp_quick_per_s, 10.0);
    EXPECT_EQ(p.ti_quick_s, 1.25);
    EXPECT_EQ(p.quick_learning_time_s, 3.0);
}

TEST(AttitudeEstimator, RejectsBadParams) {
    se::AttitudeEstimatorParams p;
    p.ti_s = 0.0;
    EXPECT_THROW(se::AttitudeEstimator{p}, std::invalid_argument);
    p = {};
    p.kp_per_s = std::nan("");
    EXPECT_THROW(se::AttitudeEstimator{p}, std::invalid_argument);
    p = {};
    p.quick_learning_time_s = -1.0;
    EXPECT_THROW(se::AttitudeEstimator{p}, std::invalid_argument);
    p = {};
    p.max_dt_s = 0.0;
    try {
        se::AttitudeEstimator e{p};
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("max_dt_s"), std::string::npos) << e.what();
    }
}

TEST(AttitudeEstimator, QuickLearningBlendsGainsOverQlTime) {
    se::AttitudeEstimator est;
    EXPECT_EQ(est.quickLearningProgress(), 0.0);
    EXPECT_DOUBLE_EQ(est.currentKp(), 10.0);
    EXPECT_DOUBLE_EQ(est.currentTi(), 1.25);
    const Vector3d g(0, 0, 9.81);
    for (int i = 0; i < 750; ++i) est.update(kDt, Vector3d::Zero(), g);  // 1.5 s
    EXPECT_NEAR(est.quickLearningProgress(), 0.5, 1e-9);
    EXPECT_NEAR(est.currentKp(), 0.5 * 2.2 + 0.5 * 10.0, 1e-9);
    EXPECT_NEAR(est.currentTi(), 0.5 * 2.65 + 0.5 * 1.25, 1e-9);
    EXPECT_FALSE(est.converged());
    for (int i = 0; i < 751; ++i) est.update(kDt, Vector3d::Zero(), g);
    EXPECT_TRUE(est.converged());
    EXPECT_DOUBLE_EQ(est.currentKp(), 2.2);
    EXPECT_DOUBLE_EQ(est.currentTi(), 2.65);
    est.reset(Quaterniond::Identity(), Vector3d::Zero(), /*quick_learning=*/false);
    EXPECT_TRUE(est.converged());
    est.reset();
    EXPECT_FALSE(est.converged());
}

TEST(AttitudeEstimator, StaticTiltConvergesAndAccNeverTouchesYaw) {
    // Robot standing still, tilted, with a yaw the estimator does not know: pitch/roll converge,
    // the estimated fused yaw stays exactly where it started.
    const Quaterniond truth = sm::quatFromFused({1.0, 0.3, -0.2, true});
    const Vector3d acc = truth.conjugate() * Vector3d(0, 0, 9.81);
    se::AttitudeEstimator est;
    est.reset(sm::quatFromYaw(-0.4));
    // 60 s: the slow PI pole (0.49 1/s at the nominal gains) has to work off the bias the integral
    // picked up during the transient.
    for (int i = 0; i < 60 * 500; ++i) est.update(kDt, Vector3d::Zero(), acc);
    const sm::FusedAngles f = est.fusedAngles();
    EXPECT_NEAR(f.fused_pitch, 0.3, 1e-9);
    EXPECT_NEAR(f.fused_roll, -0.2, 1e-9);
    EXPECT_NEAR(f.fused_yaw, -0.4, 1e-12);
    EXPECT_TRUE(f.hemi);
    EXPECT_LT(est.gyroBias().norm(), 1e-9);
}

TEST(AttitudeEstimator, YawIsCarriedByTheGyro) {
    se::AttitudeEstimator est;
    const Vector3d acc(0, 0, 9.81);
    for (int i = 0; i < 1000; ++i) est.update(kDt, Vector3d(0, 0, 1.0), acc);  // 2 s at 1 rad/s
    // Linearised trapezoidal quaternion update: about 1e-6 relative at 2 mrad per step.
    EXPECT_NEAR(est.fusedAngles().fused_yaw, 2.0, 1e-5);
    EXPECT_NEAR(est.fusedAngles().fused_pitch, 0.0, 1e-12);
    EXPECT_NEAR(est.angularVelocity().z(), 1.0, 1e-12);
}

TEST(AttitudeEstimator, ConvergesFromWrongAttitudeAndBiasBeatingTheComplementaryFilter) {
    // 30 degrees initial error, true bias 0.02 rad/s on every axis, estimate starting at 0.
    const Vector3d bias(0.02, 0.02, 0.02);
    const Quaterniond err(Eigen::AngleAxisd(30 * kDeg, Vector3d(1, 1, 0.5).normalized()));
    const RunResult r = runScripted(bias, err, 70.0, 20.0);
    std::printf(
        "scripted tilts (max %.3f rad), bias 0.02 rad/s/axis, gyro 0.005 rad/s/sqrt(Hz), acc 0.02 "
        "m/s^2, 500 Hz, t >= 20 s:\n"
        "  attitude estimator:    RMS %.3f deg, max %.3f deg\n"
        "  complementary filter:  RMS %.3f deg, max %.3f deg\n"
        "  bias estimate (%.4f, %.4f, %.4f) rad/s\n",
        r.max_tilt_rad, r.est.rms_deg, r.est.max_deg, r.cf.rms_deg, r.cf.max_deg, r.bias_est.x(),
        r.bias_est.y(), r.bias_est.z());
    EXPECT_LE(r.max_tilt_rad, 0.41);
    EXPECT_GE(r.max_tilt_rad, 0.35);
    EXPECT_LE(r.est.rms_deg, 0.5);
    EXPECT_LE(r.est.max_deg, 1.5);
    EXPECT_LT(r.est.rms_deg, r.cf.rms_deg);
    // Without a magnetometer the bias about the vertical is observable only through the tilts
    // (weakly); the horizontal part is what matters for pitch and roll. The estimate itself is
    // noisy: gyro noise N gives a stationary bias std of N / sqrt(2 Ti) = 2.2e-3 rad/s per axis,
    // and each tilt turns part of the unlearnt vertical error (~0.015 rad/s) into a horizontal
    // one of up to 0.015 sin(0.4) = 6e-3 rad/s that then has to be learnt again.
    const Vector3d e = r.bias_est - bias;
    std::printf(
        "  bias error at the end: horizontal %.4f, vertical %.4f rad/s; horizontal RMS "
        "after 20 s %.4f rad/s\n",
        (e - e.dot(r.up_body) * r.up_body).norm(), e.dot(r.up_body), r.bias_h_rms);
    EXPECT_LT(r.bias_h_rms, 0.0075);
}

TEST(AttitudeEstimator, ConvergenceTimeFromWrongAttitude) {
    // How quickly the 30 degree error and the bias are worked off (quick learning on).
    const st::EulerTrajectory tr = scriptedTilts();
    st::ImuModel model;
    model.gyro_bias_rad_s = Vector3d(0.02, 0.02, 0.02);
    st::ImuSim imu(model, 7);
    se::AttitudeEstimator est;
    est.reset(Quaterniond(Eigen::AngleAxisd(30 * kDeg, Vector3d(1, 1, 0.5).normalized())) *
              tr.orientation(0));
    double t = 0.0, last_bad = 0.0;
    while (t < 40.0) {
        t += kDt;
        const Quaterniond q = tr.orientation(t);
        const st::ImuSample s = imu.sample(q, tr.bodyRate(t), kDt);
        est.update(kDt, s.gyro, s.acc);
        const sm::FusedAngles e = est.fusedAngles(), g = sm::fusedFromQuat(q);
        if (std::max(std::fabs(e.fused_pitch - g.fused_pitch),
                     std::fabs(e.fused_roll - g.fused_roll)) > 1.0 * kDeg)
            last_bad = t;
    }
    std::printf("fused pitch/roll error stays below 1 deg from t = %.2f s on\n", last_bad);
    EXPECT_LT(last_bad, 20.0);
}

TEST(AttitudeEstimator, VariableTimeStepKeepsAccuracy) {
    const Vector3d bias(0.02, -0.015, 0.01);
    const Quaterniond err(Eigen::AngleAxisd(30 * kDeg, Vector3d(-1, 0.3, 0).normalized()));
    const RunResult r = runScripted(bias, err, 70.0, 20.0, /*dt_jitter=*/0.5, 99);
    std::printf("dt jitter +-50%%: estimator RMS %.3f deg, max %.3f deg; CF RMS %.3f deg\n",
                r.est.rms_deg, r.est.max_deg, r.cf.rms_deg);
    EXPECT_LE(r.est.rms_deg, 0.5);
    EXPECT_LE(r.est.max_deg, 1.5);
}

TEST(AttitudeEstimator, BadInputsAreSkippedAndCounted) {
    se::AttitudeEstimator est;
    const Quaterniond q0 = sm::quatFromFused({0.2, 0.1, 0.05, true});
    est.reset(q0, Vector3d(0.01, 0, 0));
    const Eigen::Vector4d q_start = est.orientation().coeffs();
    const Vector3d g = q0.conjugate() * Vector3d(0, 0, 9.81);
    const double nan = std::nan("");
    EXPECT_EQ(est.update(0.0, Vector3d::Zero(), g), se::AttitudeUpdate::kSkipped);
    EXPECT_EQ(est.update(-0.002, Vector3d::Zero(), g), se::AttitudeUpdate::kSkipped);
    EXPECT_EQ(est.update(nan, Vector3d::Zero(), g), se::AttitudeUpdate::kSkipped);
    EXPECT_EQ(est.update(INFINITY, Vector3d::Zero(), g), se::AttitudeUpdate::kSkipped);
    EXPECT_EQ(est.update(kDt, Vector3d(nan, 0, 0), g), se::AttitudeUpdate::kSkipped);
    EXPECT_EQ(est.counters().skipped_bad_dt, 4u);
    EXPECT_EQ(est.counters().skipped_bad_gyro, 1u);
    EXPECT_EQ(est.counters().updates, 0u);
    EXPECT_EQ(est.orientation().coeffs(), q_start);
    EXPECT_EQ(est.quickLearningProgress(), 0.0);

    // Zero, NaN and tiny accelerometer: gyro only, bias untouched.
    const Vector3d w(0.0, 0.0, 0.5);
    EXPECT_EQ(est.update(kDt, w, Vector3d::Zero()), se::AttitudeUpdate::kGyroOnly);
    EXPECT_EQ(est.update(kDt, w, Vector3d(nan, 0, 9.8)), se::AttitudeUpdate::kGyroOnly);
    EXPECT_EQ(est.update(kDt, w, Vector3d(0, 0, 0.1)), se::AttitudeUpdate::kGyroOnly);
    EXPECT_EQ(est.counters().no_acc_correction, 3u);
    EXPECT_EQ(est.gyroBias(), Vector3d(0.01, 0, 0));
    EXPECT_TRUE(est.orientation().coeffs().allFinite());
    EXPECT_NEAR(est.orientation().norm(), 1.0, 1e-15);
    // Gyro (minus bias) integrated: 3 steps of (0.5 about z - 0.01 about x).
    const Quaterniond expected =
        q0 * Quaterniond(Eigen::AngleAxisd(3 * kDt * Vector3d(-0.01, 0, 0.5).norm(),
                                           Vector3d(-0.01, 0, 0.5).normalized()));
    EXPECT_LT(sm::rotationAngleBetween(est.orientation(), expected), 1e-9);

    EXPECT_EQ(est.update(5.0, Vector3d::Zero(), g), se::AttitudeUpdate::kFull);
    EXPECT_EQ(est.counters().clamped_dt, 1u);
    EXPECT_EQ(est.counters().updates, 4u);
}

TEST(AttitudeEstimator, InfiniteTiDisablesBiasLearning) {
    se::AttitudeEstimatorParams p;
    p.ti_s = INFINITY;
    p.ti_quick_s = INFINITY;
    se::AttitudeEstimator est(p);
    const Vector3d acc = sm::quatFromFused({0, 0.2, 0.1, true}).conjugate() * Vector3d(0, 0, 9.8);
    for (int i = 0; i < 2000; ++i) est.update(kDt, Vector3d(0.01, 0.0, 0.0), acc);
    EXPECT_EQ(est.gyroBias(), Vector3d::Zero());
    // Pure P: a steady tilt error of about bias / Kp remains.
    EXPECT_NEAR(std::fabs(est.fusedAngles().fused_roll - 0.1), 0.01 / 2.2, 1e-3);
}

TEST(AttitudeEstimator, ResetSetsStateAndIsDeterministic) {
    se::AttitudeEstimator a, b;
    const Quaterniond q = sm::quatFromFused({0.5, -0.2, 0.1, true});
    a.reset(q, Vector3d(0.001, 0.002, 0.003));
    EXPECT_LT(sm::rotationAngleBetween(a.orientation(), q), 1e-15);
    EXPECT_EQ(a.gyroBias(), Vector3d(0.001, 0.002, 0.003));
    a.reset(Quaterniond(2.0, 0.0, 0.0, 0.0));  // normalised
    EXPECT_NEAR(a.orientation().w(), 1.0, 1e-16);
    b.reset();
    st::ImuSim imu_a(st::ImuModel{}, 5), imu_b(st::ImuModel{}, 5);
    for (int i = 0; i < 1000; ++i) {
        const st::ImuSample sa = imu_a.sample(Quaterniond::Identity(), Vector3d::Zero(), kDt);
        const st::ImuSample sb = imu_b.sample(Quaterniond::Identity(), Vector3d::Zero(), kDt);
        a.update(kDt, sa.gyro, sa.acc);
        b.update(kDt, sb.gyro, sb.acc);
    }
    EXPECT_EQ(a.orientation().coeffs(), b.orientation().coeffs());
    EXPECT_EQ(a.gyroBias(), b.gyroBias());
}

TEST(AttitudeEstimator, RecoversFromUpsideDownStart) {
    // 150 degrees off: the correction sin(error) is small at first but not zero.
    const Vector3d acc(0, 0, 9.81);
    se::AttitudeEstimator est;
    est.reset(Quaterniond(Eigen::AngleAxisd(150 * kDeg, Vector3d::UnitX())));
    for (int i = 0; i < 40 * 500; ++i) est.update(kDt, Vector3d::Zero(), acc);
    EXPECT_LT(sm::tiltFromQuat(est.orientation()).tilt_angle, 0.1 * kDeg);
}

TEST(ComplementaryFilter, ConvergesToStaticTiltAndKeepsYaw) {
    const Quaterniond truth = sm::quatFromFused({1.0, -0.25, 0.3, true});
    const Vector3d acc = truth.conjugate() * Vector3d(0, 0, 9.81);
    se::ComplementaryFilter cf;
    cf.reset(sm::quatFromYaw(0.3));
    for (int i = 0; i < 5000; ++i) ASSERT_TRUE(cf.update(kDt, Vector3d::Zero(), acc));
    EXPECT_NEAR(cf.fusedAngles().fused_pitch, -0.25, 1e-9);
    EXPECT_NEAR(cf.fusedAngles().fused_roll, 0.3, 1e-9);
    EXPECT_NEAR(cf.fusedAngles().fused_yaw, 0.3, 1e-9);
}

TEST(ComplementaryFilter, UncorrectedBiasLeavesBiasTimesTauError) {
    se::ComplementaryFilter cf;  // tau 0.5 s
    const Vector3d acc(0, 0, 9.81);
    for (int i = 0; i < 5000; ++i) cf.update(kDt, Vector3d(0.02, 0, 0), acc);
    EXPECT_NEAR(cf.fusedAngles().fused_roll, 0.02 * 0.5, 2e-4);
    cf.setGyroBias(Vector3d(0.02, 0, 0));  // a known bias can be given to it
    for (int i = 0; i < 5000; ++i) cf.update(kDt, Vector3d(0.02, 0, 0), acc);
    EXPECT_NEAR(cf.fusedAngles().fused_roll, 0.0, 1e-9);
}

TEST(ComplementaryFilter, BadInputs) {
    se::ComplementaryFilter cf;
    EXPECT_FALSE(cf.update(0.0, Vector3d::Zero(), Vector3d(0, 0, 9.8)));
    EXPECT_FALSE(cf.update(kDt, Vector3d(std::nan(""), 0, 0), Vector3d(0, 0, 9.8)));
    EXPECT_TRUE(cf.update(kDt, Vector3d(0, 0, 1), Vector3d::Zero()));
    EXPECT_EQ(cf.counters().skipped, 2u);
    EXPECT_EQ(cf.counters().no_acc_correction, 1u);
    EXPECT_NEAR(cf.fusedAngles().fused_yaw, kDt, 1e-15);
    se::ComplementaryFilterParams p;
    p.time_constant_s = -1.0;
    EXPECT_THROW(se::ComplementaryFilter{p}, std::invalid_argument);
}

TEST(AttitudeEstimator, TrustBandIgnoresImpactsButNotGravity) {
    // Upright, at rest, with short "impacts": |a| = g + 4 m/s^2 and 2 m/s^2 backwards for 30 ms of
    // every 500 ms (a heel strike). Without the band the impacts pull the pitch estimate off
    // (their tilt never averages out: the rest of the stride is at |a| = g); with a 2 m/s^2 band
    // they get no weight at all.
    auto run = [](double band) {
        se::AttitudeEstimatorParams p;
        p.acc_trust_band_m_s2 = band;
        se::AttitudeEstimator est(p);
        est.reset(Quaterniond::Identity(), Vector3d::Zero(), false);
        double worst = 0.0;
        for (int i = 0; i < 20 * 500; ++i) {
            const bool impact = (i % 250) < 15;
            const Vector3d acc = impact ? Vector3d(-2.0, 0, 9.81 + 4.0) : Vector3d(0, 0, 9.81);
            est.update(kDt, Vector3d::Zero(), acc);
            worst = std::max(worst, std::abs(est.fusedAngles().fused_pitch));
        }
        return worst;
    };
    const double without = run(0.0), with = run(2.0);
    std::printf("impacts: worst pitch error without trust band %.3f deg, with %.3f deg\n",
                without / kDeg, with / kDeg);
    EXPECT_GT(without, 0.3 * kDeg);
    EXPECT_LT(with, 1e-9);

    // Inside the band the accelerometer still corrects a wrong start (|a| = g exactly).
    se::AttitudeEstimatorParams p;
    p.acc_trust_band_m_s2 = 2.0;
    se::AttitudeEstimator est(p);
    est.reset(sm::quatFromFused({0.0, 0.2, -0.1, true}), Vector3d::Zero(), false);
    for (int i = 0; i < 60 * 500; ++i) est.update(kDt, Vector3d::Zero(), Vector3d(0, 0, 9.80665));
    EXPECT_NEAR(est.fusedAngles().fused_pitch, 0.0, 1e-6);
    EXPECT_NEAR(est.fusedAngles().fused_roll, 0.0, 1e-6);

    p.acc_trust_band_m_s2 = -1.0;
    EXPECT_THROW(se::AttitudeEstimator{p}, std::invalid_argument);
}
