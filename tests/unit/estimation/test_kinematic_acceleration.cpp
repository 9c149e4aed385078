// KinematicAcceleration: the IMU's linear acceleration from the leg kinematics with the support
// sole fixed, through the gyro-only attitude and the cascaded state-variable filters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "stride/estimation/kinematic_acceleration.hpp"

namespace se = stride::estimation;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kDt = 0.002;  // estimator tick

// A trunk swaying over a fixed support sole: world position of the IMU
// p_w(t) = s_w + R(t) (imu - s_trunk(t)); here the trunk translates sinusoidally (lateral sway
// 1 Hz, 30 mm; vertical bob 2 Hz, 8 mm) and rolls 3 deg at 1 Hz, the sole fixed in the world.
struct Sway {
    Vector3d imu{-0.03, 0.0, 0.05};
    Vector3d sole_world{0.0, 0.055, -0.45};
    Vector3d trunkPos(double t) const {
        return {0.0, 0.03 * std::sin(2 * std::numbers::pi * t),
                0.008 * std::sin(4 * std::numbers::pi * t)};
    }
    Vector3d trunkAcc(double t) const {
        return {0.0, -0.03 * std::pow(2 * std::numbers::pi, 2) * std::sin(2 * std::numbers::pi * t),
                -0.008 * std::pow(4 * std::numbers::pi, 2) * std::sin(4 * std::numbers::pi * t)};
    }
    double roll(double t) const {
        return 3.0 * std::numbers::pi / 180 * std::sin(2 * std::numbers::pi * t);
    }
    double rollRate(double t) const {
        return 3.0 * std::numbers::pi / 180 * 2 * std::numbers::pi *
               std::cos(2 * std::numbers::pi * t);
    }
    double rollAcc(double t) const {
        return -3.0 * std::numbers::pi / 180 * std::pow(2 * std::numbers::pi, 2) *
               std::sin(2 * std::numbers::pi * t);
    }
    Matrix3d R(double t) const { return AngleAxisd(roll(t), Vector3d::UnitX()).toRotationMatrix(); }
    // Sole in trunk coordinates (what the leg kinematics give).
    Vector3d soleInTrunk(double t, const Vector3d& sole_w) const {
        return R(t).transpose() * (sole_w - trunkPos(t));
    }
    // True IMU acceleration in trunk coordinates: trunk acceleration plus the rigid-body terms.
    Vector3d imuAccTrunk(double t) const {
        const Vector3d w(rollRate(t), 0, 0), wd(rollAcc(t), 0, 0);
        const Vector3d r = R(t) * imu;
        const Vector3d a_w = trunkAcc(t) + wd.cross(r) + w.cross(w.cross(r));
        return R(t).transpose() * a_w;
    }
};

}  // namespace

TEST(KinematicAcceleration, RecoversTheSwayAccelerationWithTheFilterDelayOnly) {
    const Sway sw;
    se::KinematicAccelerationParams p;
    p.imu_position_m = sw.imu;
    se::KinematicAcceleration ka(p);
    double sum_err = 0, sum_true = 0;
    int n = 0;
    const Vector3d other_sole(0, -0.055, -0.45);
    for (int i = 0; i <= 5000; ++i) {
        const double t = i * kDt;
        if (i > 0) ka.propagate(kDt, Vector3d(sw.rollRate(t - 0.5 * kDt), 0, 0));
        const Vector3d soles[2] = {sw.soleInTrunk(t, sw.sole_world),
                                   sw.soleInTrunk(t, other_sole) + Vector3d(0, 0, 0.03)};
        const Vector3d a = ka.update(i == 0 ? 0.0 : kDt, soles, 0);
        if (t < 2.0) continue;  // filter transient
        // The cascade delays by about 2 * 2 zeta / w_c = 22.5 ms: compare with the truth then.
        const Vector3d truth = sw.imuAccTrunk(t - 0.0225);
        sum_err += (a - truth).squaredNorm();
        sum_true += truth.squaredNorm();
        ++n;
    }
    const double rel = std::sqrt(sum_err / sum_true);
    std::printf("sway: relative RMS error of the kinematic acceleration %.3f (%d samples)\n", rel,
                n);
    EXPECT_LT(rel, 0.1);
}

TEST(KinematicAcceleration, ConstantAttitudeErrorCancels) {
    // Same motion twice: once with the gyro-only attitude right, once 10 deg off. Integrating the
    // same rates from a different start gives R_g = E R(t) with a constant E, which cancels in
    // R_g^T d''(R_g r) / dt^2.
    const Sway sw;
    se::KinematicAccelerationParams p;
    p.imu_position_m = sw.imu;
    se::KinematicAcceleration a1(p), a2(p);
    a2.propagate(1.0, Vector3d(0.1745, 0, 0));  // 10 deg about x in 1 s, before the motion
    double max_diff = 0;
    for (int i = 0; i <= 2000; ++i) {
        const double t = i * kDt;
        const Vector3d rate(sw.rollRate(t - 0.5 * kDt), 0, 0);
        if (i > 0) {
            a1.propagate(kDt, rate);
            a2.propagate(kDt, rate);
        }
        const Vector3d soles[2] = {sw.soleInTrunk(t, sw.sole_world), Vector3d(0, -0.1, -0.3)};
        const double dt = i == 0 ? 0.0 : kDt;
        max_diff = std::max(max_diff, (a1.update(dt, soles, 0) - a2.update(dt, soles, 0)).norm());
    }
    EXPECT_LT(max_diff, 1e-9);
}

TEST(KinematicAcceleration, SupportSwitchDoesNotJump) {
    // Trunk at rest over two fixed soles; the support alternates every 0.25 s: no acceleration.
    se::KinematicAccelerationParams p;
    p.imu_position_m = Vector3d(-0.03, 0, 0.05);
    se::KinematicAcceleration ka(p);
    const Vector3d soles[2] = {Vector3d(0.01, 0.055, -0.45), Vector3d(-0.02, -0.06, -0.44)};
    double worst = 0;
    for (int i = 0; i <= 2000; ++i) {
        const int support = (i / 125) % 2;
        worst = std::max(worst, ka.update(i == 0 ? 0.0 : kDt, soles, support).norm());
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(KinematicAcceleration, EncoderQuantizationIsFiltered) {
    // Trunk at rest, the sole position quantized and jittering by one encoder count (1.5 mrad at
    // 0.45 m = 0.7 mm) at random, independently each tick in x and y: white noise of variance
    // s^2 = 2/3 (0.7 mm)^2 per axis at dt. The cascade's acceleration output is
    // H(s) = s^2 w_c^4 / (s^2 + 2 zeta w_c s + w_c^2)^2; for zeta = 1/sqrt(2) (Butterworth) its
    // noise gain is (1/2pi) int |H(jw)|^2 dw = w_c^5 sqrt(2) / 16, so the output RMS per axis is
    // s sqrt(dt w_c^5 sqrt(2) / 16) (1.35 m/s^2 at 20 Hz; the semi-implicit Euler discretisation
    // at w_c dt = 0.25 adds ~15 %). A single stage passes white noise at its high-frequency gain
    // w_c^2: s w_c^2 = 9 m/s^2 RMS per axis. Asserted: the RMS within 25 % of the cascade's design
    // figure (above and below: an output stuck at zero is no filter either) and under a quarter
    // of the single stage's.
    // Finding (issue 18): the worst |a| of this run is ~5-6.5 m/s^2 depending on the draw, at
    // the 6 m/s^2 clamp the test used to be bounded by, and ~2.2 m/s^2 RMS: per-tick one-count
    // jitter is not "small" at the 20 Hz cutoff. It is the attitude filter (Kp = 2.2 /s, a
    // low-pass over this noise that lies around w_c) that takes it down, to an estimated
    // ~0.15 deg RMS of tilt for this worst case of a count of jitter on every tick.
    se::KinematicAccelerationParams p;
    se::KinematicAcceleration ka(p);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> count(-1, 1);
    const double count_m = 0.0007;
    double worst = 0, sum_sq[2] = {0, 0};
    int n = 0;
    for (int i = 0; i <= 5000; ++i) {
        const Vector3d sole(count_m * count(rng), count_m * count(rng), -0.45);
        const Vector3d soles[2] = {sole, Vector3d(0, -0.1, -0.45)};
        const Vector3d a = ka.update(i == 0 ? 0.0 : kDt, soles, 0);
        if (i <= 100) continue;  // filter start
        worst = std::max(worst, a.norm());
        sum_sq[0] += a.x() * a.x();
        sum_sq[1] += a.y() * a.y();
        ++n;
    }
    const double wc = 2 * std::numbers::pi * p.cutoff_hz;
    const double sigma_m = count_m * std::sqrt(2.0 / 3.0);
    const double design_rms = sigma_m * std::sqrt(kDt * std::pow(wc, 5) * std::sqrt(2.0) / 16.0);
    const double single_stage_rms = sigma_m * wc * wc;
    for (int k = 0; k < 2; ++k) {
        const double rms = std::sqrt(sum_sq[k] / n);
        std::printf(
            "quantization, axis %c: RMS %.2f m/s^2 (cascade design %.2f, single stage "
            "%.2f)\n",
            "xy"[k], rms, design_rms, single_stage_rms);
        EXPECT_GT(rms, 0.75 * design_rms);
        EXPECT_LT(rms, 1.25 * design_rms);
        EXPECT_LT(rms, 0.25 * single_stage_rms);
    }
    std::printf("quantization: worst |a| %.2f m/s^2 (clamp %.1f), %d samples\n", worst,
                p.max_accel_m_s2, n);
    ASSERT_EQ(n, 4900);
}

TEST(KinematicAcceleration, DisabledClampedAndBadInputs) {
    se::KinematicAccelerationParams p;
    p.enabled = false;
    se::KinematicAcceleration off(p);
    Vector3d soles[2] = {Vector3d(0, 0, -0.45), Vector3d(0, -0.1, -0.45)};
    off.update(0.0, soles, 0);
    soles[0].z() = -0.40;
    EXPECT_EQ(off.update(kDt, soles, 0), Vector3d::Zero());
    EXPECT_EQ(off.compensate(Vector3d(1, 2, 3)), Vector3d(1, 2, 3));

    p.enabled = true;
    p.max_accel_m_s2 = 3.0;
    se::KinematicAcceleration on(p);
    soles[0].z() = -0.45;
    on.update(0.0, soles, 0);
    soles[0].z() = -0.35;  // 0.1 m jump in one tick
    EXPECT_NEAR(on.update(kDt, soles, 0).norm(), 3.0, 1e-12);
    EXPECT_THROW(on.update(kDt, soles, 2), std::invalid_argument);
    // A gap restarts at rest.
    EXPECT_EQ(on.update(1.0, soles, 0), Vector3d::Zero());

    p.cutoff_hz = 0.0;
    EXPECT_THROW(se::KinematicAcceleration{p}, std::invalid_argument);
}
