// Google Benchmark: one update of the attitude estimator, the complementary filter and the gyro
// bias auto-calibration, and the rotation / fused angle conversions.
// Run: build/bin/bench_estimation (or `tools/stride bench`).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/complementary_filter.hpp"
#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/math/rotations.hpp"

namespace se = stride::estimation;
namespace sm = stride::math;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr std::size_t kN = 1024;  // inputs cycled through, so nothing is constant-folded
constexpr double kDt = 1.0 / 500.0;

struct Imu {
    Vector3d gyro, acc;
};

const std::vector<Imu>& imuSamples() {
    static const std::vector<Imu> s = [] {
        std::mt19937_64 rng(1);
        std::normal_distribution<double> n(0.0, 1.0);
        std::vector<Imu> v(kN);
        for (Imu& x : v) {
            x.gyro = Vector3d(0.02 + 0.1 * n(rng), -0.01 + 0.1 * n(rng), 0.1 * n(rng));
            x.acc = Vector3d(0.5 + 0.02 * n(rng), -0.3 + 0.02 * n(rng), 9.78 + 0.02 * n(rng));
        }
        return v;
    }();
    return s;
}

const std::vector<Quaterniond>& quats() {
    static const std::vector<Quaterniond> q = [] {
        std::mt19937_64 rng(2);
        std::normal_distribution<double> n(0.0, 1.0);
        std::vector<Quaterniond> v(kN);
        for (Quaterniond& x : v) x = Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
        return v;
    }();
    return q;
}

void BM_AttitudeEstimatorUpdate(benchmark::State& state) {
    se::AttitudeEstimator est;
    const auto& s = imuSamples();
    std::size_t i = 0;
    for (auto _ : state) {
        const Imu& x = s[i++ % kN];
        benchmark::DoNotOptimize(est.update(kDt, x.gyro, x.acc));
        benchmark::DoNotOptimize(est.orientation());
    }
}
BENCHMARK(BM_AttitudeEstimatorUpdate);

void BM_AttitudeEstimatorUpdateAndFusedAngles(benchmark::State& state) {
    se::AttitudeEstimator est;
    const auto& s = imuSamples();
    std::size_t i = 0;
    for (auto _ : state) {
        const Imu& x = s[i++ % kN];
        est.update(kDt, x.gyro, x.acc);
        benchmark::DoNotOptimize(est.fusedAngles());
    }
}
BENCHMARK(BM_AttitudeEstimatorUpdateAndFusedAngles);

void BM_ComplementaryFilterUpdate(benchmark::State& state) {
    se::ComplementaryFilter cf;
    const auto& s = imuSamples();
    std::size_t i = 0;
    for (auto _ : state) {
        const Imu& x = s[i++ % kN];
        benchmark::DoNotOptimize(cf.update(kDt, x.gyro, x.acc));
    }
}
BENCHMARK(BM_ComplementaryFilterUpdate);

void BM_GyroBiasAutoCalibrationUpdate(benchmark::State& state) {
    se::GyroBiasAutoCalibrator cal;
    const auto& s = imuSamples();
    std::size_t i = 0;
    for (auto _ : state) {
        const Imu& x = s[i++ % kN];
        benchmark::DoNotOptimize(cal.update(kDt, x.gyro, x.acc).bias_rad_s);
    }
}
BENCHMARK(BM_GyroBiasAutoCalibrationUpdate);

template <typename F>
void convBench(benchmark::State& state, F f) {
    const auto& q = quats();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(f(q[i++ % kN]));
}

void BM_FusedFromQuat(benchmark::State& st) {
    convBench(st, sm::fusedFromQuat);
}
BENCHMARK(BM_FusedFromQuat);

void BM_QuatFromFused(benchmark::State& state) {
    std::vector<sm::FusedAngles> f;
    for (const Quaterniond& q : quats()) f.push_back(sm::fusedFromQuat(q));
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(sm::quatFromFused(f[i++ % kN]));
}
BENCHMARK(BM_QuatFromFused);

void BM_FusedFromRotmat(benchmark::State& state) {
    std::vector<Eigen::Matrix3d> r;
    for (const Quaterniond& q : quats()) r.push_back(q.toRotationMatrix());
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(sm::fusedFromRotmat(r[i++ % kN]));
}
BENCHMARK(BM_FusedFromRotmat);

void BM_TiltFromQuat(benchmark::State& st) {
    convBench(st, sm::tiltFromQuat);
}
BENCHMARK(BM_TiltFromQuat);

void BM_QuatFromTilt(benchmark::State& state) {
    std::vector<sm::TiltAngles> t;
    for (const Quaterniond& q : quats()) t.push_back(sm::tiltFromQuat(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sm::quatFromTilt(t[i++ % kN]));
    }
}
BENCHMARK(BM_QuatFromTilt);

void BM_EulerFromQuat(benchmark::State& st) {
    convBench(st, sm::eulerFromQuat);
}
BENCHMARK(BM_EulerFromQuat);

void BM_FusedYawOfQuat(benchmark::State& st) {
    convBench(st, sm::fusedYawOfQuat);
}
BENCHMARK(BM_FusedYawOfQuat);

void BM_RemoveFusedYaw(benchmark::State& st) {
    convBench(st, [](const Quaterniond& q) { return sm::removeFusedYaw(q); });
}
BENCHMARK(BM_RemoveFusedYaw);

void BM_TiltQuatFromUpVector(benchmark::State& state) {
    const auto& s = imuSamples();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(sm::tiltQuatFromUpVector(s[i++ % kN].acc));
}
BENCHMARK(BM_TiltQuatFromUpVector);

}  // namespace
