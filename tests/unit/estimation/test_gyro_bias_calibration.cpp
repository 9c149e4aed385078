// Gyro bias auto-calibration: rest detection and bias convergence on synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "imu_sim.hpp"
#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/math/rotations.hpp"

namespace se = stride::estimation;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDt = 1.0 / 500.0;

// Robot motion: walking-like sway and bobbing (rates and accelerations well above the noise).
struct Motion {
    st::EulerTrajectory tr;
    Motion() {
        tr.pitch.sine(0.06, 0.9).sine(0.03, 1.8, 0.5);
        tr.roll.sine(0.08, 0.9, 1.2);
        tr.yaw.sine(0.2, 0.25);
    }
    Vector3d linAcc(double t) const {
        const double w = 2 * std::numbers::pi * 1.8;
        return Vector3d(0.5 * std::sin(w * t), 0.3 * std::cos(0.5 * w * t), 1.0 * std::sin(w * t));
    }
};

struct Phase {
    double duration_s;
    bool moving;
};

// Feeds phases of motion and rest; calls `each(t, state, moving)` after every sample.
void run(se::GyroBiasAutoCalibrator& cal, st::ImuSim& imu, const std::vector<Phase>& phases,
         const std::function<void(double, const se::GyroBiasAutoCalibrationState&, bool)>& each) {
    const Motion motion;
    double t = 0.0;
    for (const Phase& ph : phases) {
        const double t_end = t + ph.duration_s;
        while (t < t_end - 1e-12) {
            t += kDt;
            st::ImuSample s =
                ph.moving ? imu.sample(motion.tr.orientation(t), motion.tr.bodyRate(t), kDt,
                                       motion.linAcc(t))
                          : imu.sample(stride::math::quatFromYaw(0.3), Vector3d::Zero(), kDt);
            each(t, cal.update(kDt, s.gyro, s.acc), ph.moving);
        }
    }
}

}  // namespace

TEST(GyroBiasAutoCalibration, LowNoiseImuConvergesWithin10sOfRest) {
    // Tactical-grade-ish consumer IMU (BMI088 class, 2.5e-4 rad/s/sqrt(Hz)).
    st::ImuModel m;
    m.gyro_noise_density_rad_s_sqrt_hz = 2.5e-4;
    m.gyro_bias_rad_s = Vector3d(0.02, -0.015, 0.01);
    st::ImuSim imu(m, 31);
    se::GyroBiasAutoCalibrator cal(st::biasParams500Hz());
    const double tol = 0.1 * m.gyro_bias_rad_s.norm();
    double last_bad = 0.0;
    bool rest_seen_while_moving = false;
    run(cal, imu, {{5.0, true}, {10.0, false}},
        [&](double t, const se::GyroBiasAutoCalibrationState& s, bool moving) {
            if (moving && s.resting) rest_seen_while_moving = true;
            if ((s.bias_rad_s - m.gyro_bias_rad_s).norm() > tol) last_bad = t;
        });
    const se::GyroBiasAutoCalibrationState& s = cal.state();
    std::printf(
        "low-noise IMU: bias within 10%% from %.2f s after rest start; final error %.2e "
        "rad/s, confidence %.2f, std %.1e\n",
        last_bad - 5.0, (s.bias_rad_s - m.gyro_bias_rad_s).norm(), s.confidence,
        s.bias_std_rad_s.maxCoeff());
    EXPECT_FALSE(rest_seen_while_moving);
    EXPECT_TRUE(s.resting);
    EXPECT_EQ(s.rest_intervals, 1u);
    EXPECT_LT(last_bad - 5.0, 10.0);
    EXPECT_LT(last_bad - 5.0, 3.0);  // in practice: window + min rest + a little
    EXPECT_LT((s.bias_rad_s - m.gyro_bias_rad_s).norm(), 0.02 * m.gyro_bias_rad_s.norm());
    EXPECT_GT(s.confidence, 0.25);
}

TEST(GyroBiasAutoCalibration, BriefNoiseReachesTheStatisticalLimit) {
    // 0.005 rad/s/sqrt(Hz): after T s of averaged rest the best possible per-axis error is
    // 0.005 / sqrt(T) (1.6e-3 rad/s at 10 s, i.e. 10 % of 0.02 rad/s is only ~1.3 sigma per axis).
    // Check the estimate is within 3.5 sigma of that limit on every axis after 10 s and 40 s.
    st::ImuModel m;
    m.gyro_bias_rad_s = Vector3d(0.02, -0.015, 0.01);
    double worst_sigma = 0.0;
    for (std::uint64_t seed = 40; seed < 50; ++seed) {
        st::ImuSim imu(m, seed);
        se::GyroBiasAutoCalibrator cal(st::biasParams500Hz());
        run(cal, imu, {{4.0, true}, {10.0, false}}, [](double, const auto&, bool) {});
        const se::GyroBiasAutoCalibrationState s10 = cal.state();
        run(cal, imu, {{30.0, false}}, [](double, const auto&, bool) {});
        const se::GyroBiasAutoCalibrationState& s40 = cal.state();
        for (const auto* s : {&s10, &s40}) {
            const double limit = m.gyro_noise_density_rad_s_sqrt_hz / std::sqrt(s->averaged_time_s);
            const double err = (s->bias_rad_s - m.gyro_bias_rad_s).cwiseAbs().maxCoeff();
            worst_sigma = std::max(worst_sigma, err / limit);
            EXPECT_LT(err, 3.5 * limit) << seed;
            // The reported std matches the limit.
            EXPECT_NEAR(s->bias_std_rad_s.maxCoeff() / limit, 1.0, 0.15) << seed;
        }
        std::printf(
            "seed %2llu: error after 10 s rest %.2e (%.0f %% of |b|), after 40 s %.2e (%.0f "
            "%%), averaged %.1f / %.1f s\n",
            static_cast<unsigned long long>(seed), (s10.bias_rad_s - m.gyro_bias_rad_s).norm(),
            100 * (s10.bias_rad_s - m.gyro_bias_rad_s).norm() / m.gyro_bias_rad_s.norm(),
            (s40.bias_rad_s - m.gyro_bias_rad_s).norm(),
            100 * (s40.bias_rad_s - m.gyro_bias_rad_s).norm() / m.gyro_bias_rad_s.norm(),
            s10.averaged_time_s, s40.averaged_time_s);
    }
    std::printf("worst per-axis error: %.2f x the statistical limit\n", worst_sigma);
}

TEST(GyroBiasAutoCalibration, MotionIsNeverTakenForRestAndDoesNotMoveTheBias) {
    st::ImuModel m;
    m.gyro_bias_rad_s = Vector3d(-0.01, 0.02, 0.005);
    st::ImuSim imu(m, 32);
    se::GyroBiasAutoCalibrator cal(st::biasParams500Hz());
    Vector3d bias_at_motion_start = Vector3d::Zero();
    double max_bias_change_moving = 0.0;
    int latency = 0, max_latency = 0;
    bool was_moving = false;
    run(cal, imu, {{8.0, false}, {10.0, true}, {8.0, false}, {10.0, true}},
        [&](double, const se::GyroBiasAutoCalibrationState& s, bool moving) {
            if (moving && !was_moving) {
                bias_at_motion_start = s.bias_rad_s;
                latency = 0;
            }
            if (moving) {
                max_bias_change_moving =
                    std::max(max_bias_change_moving, (s.bias_rad_s - bias_at_motion_start).norm());
                if (s.resting) max_latency = std::max(max_latency, ++latency);
            }
            was_moving = moving;
        });
    std::printf("motion detected after at most %d samples; bias moved %.1e rad/s while moving\n",
                max_latency, max_bias_change_moving);
    // The detector sees a motion a few samples late (it is a window statistic); the samples it
    // commits meanwhile are old rest samples, never motion ones.
    EXPECT_LE(max_latency, 10);
    EXPECT_LT(max_bias_change_moving, 2e-4);
    EXPECT_EQ(cal.state().rest_intervals, 2u);
    EXPECT_EQ(cal.state().bias_changes, 0u);
    EXPECT_LT((cal.state().bias_rad_s - m.gyro_bias_rad_s).norm(), 0.004);
}

TEST(GyroBiasAutoCalibration, ConstantRateTurnIsNotRest) {
    // A turn at 0.5 rad/s about the vertical has no gyro or acc variance: only the bias bound
    // tells it apart.
    st::ImuModel m;
    st::ImuSim imu(m, 33);
    se::GyroBiasAutoCalibrator cal(st::biasParams500Hz());
    for (int i = 0; i < 10 * 500; ++i) {
        const double t = i * kDt;
        const st::ImuSample s =
            imu.sample(stride::math::quatFromYaw(0.5 * t), Vector3d(0, 0, 0.5), kDt);
        ASSERT_FALSE(cal.update(kDt, s.gyro, s.acc).resting) << t;
    }
    EXPECT_EQ(cal.state().confidence, 0.0);
}

TEST(GyroBiasAutoCalibration, FollowsASuddenBiasChange) {
    // The bias jumps (e.g. temperature shock) while the robot moves; the next rest interval
    // detects the change after change_test_time_s and replaces the long-averaged old estimate.
    st::ImuModel m;
    m.gyro_noise_density_rad_s_sqrt_hz = 1e-3;
    m.gyro_bias_rad_s = Vector3d(0.01, 0.01, 0.01);
    st::ImuSim imu(m, 34);
    se::GyroBiasAutoCalibrator cal(st::biasParams500Hz());
    run(cal, imu, {{40.0, false}}, [](double, const auto&, bool) {});
    EXPECT_LT((cal.state().bias_rad_s - m.gyro_bias_rad_s).norm(), 5e-4);
    EXPECT_EQ(cal.state().confidence, 1.0);
    run(cal, imu, {{5.0, true}}, [](double, const auto&, bool) {});
    EXPECT_NEAR(cal.state().confidence, std::exp(-5.0 / 300.0), 1e-3);  // forgetting
    imu.model().gyro_bias_rad_s = Vector3d(-0.02, 0.03, 0.0);
    double last_bad = 0.0;
    run(cal, imu, {{5.0, true}, {10.0, false}},
        [&](double t, const se::GyroBiasAutoCalibrationState& s, bool) {
            if ((s.bias_rad_s - imu.model().gyro_bias_rad_s).norm() > 0.1 * 0.036) last_bad = t;
        });
    std::printf(
        "after a bias jump: within 10 %% %.2f s after rest start, error %.2e rad/s after "
        "10 s\n",
        last_bad - 5.0, (cal.state().bias_rad_s - imu.model().gyro_bias_rad_s).norm());
    EXPECT_EQ(cal.state().bias_changes, 1u);
    EXPECT_LT(last_bad - 5.0, 5.0);
    EXPECT_LT((cal.state().bias_rad_s - imu.model().gyro_bias_rad_s).norm(), 1e-3);
    // forget(): the next samples replace the estimate from scratch.
    imu.model().gyro_bias_rad_s = Vector3d(0.0, 0.0, 0.004);  // a small change: not a jump
    run(cal, imu, {{2.0, true}}, [](double, const auto&, bool) {});
    cal.forget();
    EXPECT_EQ(cal.state().confidence, 0.0);
    run(cal, imu, {{5.0, false}}, [](double, const auto&, bool) {});
    EXPECT_LT((cal.state().bias_rad_s - imu.model().gyro_bias_rad_s).norm(), 1e-3);
}

TEST(GyroBiasAutoCalibration, BadSamplesAndParams) {
    se::GyroBiasAutoCalibrator cal(st::biasParams500Hz(), Vector3d(0.01, 0, 0));
    EXPECT_EQ(cal.state().bias_rad_s, Vector3d(0.01, 0, 0));
    EXPECT_EQ(cal.state().confidence, 0.0);
    EXPECT_TRUE(std::isinf(cal.state().bias_std_rad_s.x()));
    const double nan = std::nan("");
    cal.update(0.0, Vector3d::Zero(), Vector3d(0, 0, 9.8));
    cal.update(kDt, Vector3d(nan, 0, 0), Vector3d(0, 0, 9.8));
    cal.update(kDt, Vector3d::Zero(), Vector3d(0, INFINITY, 9.8));
    EXPECT_EQ(cal.state().rejected_samples, 3u);
    // A bad sample in the middle of a rest does not end it.
    st::ImuSim imu(st::ImuModel{}, 35);
    bool ended = false;
    for (int i = 0; i < 5 * 500; ++i) {
        const st::ImuSample s = imu.sample(Quaterniond::Identity(), Vector3d::Zero(), kDt);
        const bool before = cal.state().resting;
        cal.update(kDt, s.gyro, s.acc);
        if (i == 2000) cal.update(kDt, Vector3d(nan, 0, 0), s.acc);
        if (before && !cal.state().resting) ended = true;
    }
    EXPECT_TRUE(cal.state().resting);
    EXPECT_FALSE(ended);
    cal.reset();
    EXPECT_FALSE(cal.state().resting);
    EXPECT_EQ(cal.state().bias_rad_s, Vector3d::Zero());

    se::GyroBiasAutoCalibrationParams p = st::biasParams500Hz();
    p.window_s = 0.001;
    EXPECT_THROW(se::GyroBiasAutoCalibrator{p}, std::invalid_argument);
    p = st::biasParams500Hz();
    p.max_gyro_std_rad_s = -1.0;
    EXPECT_THROW(se::GyroBiasAutoCalibrator{p}, std::invalid_argument);
}
