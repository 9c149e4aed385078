// State estimation in the simulator (issue 3): the real group in lockstep with realistic IMU
// errors; accuracy of this estimator and of the plain complementary filter baseline (logged by the
// estimator on EST_STATE_BASELINE) against SIM_TRUTH, the IMU calibrations, the kinematic CoM, the
// compute time, and a replay of the live log into a fresh estimator. Every figure is printed.
//
// Each test is self-contained, since ctest runs them in any order and in parallel: the standing
// test calibrates first (est_calib_static), then loads that calibration as a robot would.
// Calibration files go to the build tree, never the repository.

#include <gtest/gtest.h>

#include <cstdlib>

#include <stride/est_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <regex>
#include <set>

#include "harness.hpp"
#include "truth_compare.hpp"

using namespace stride::testing;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Fused pitch and roll of a quaternion (w, x, y, z): theta = asin(-R20), phi = asin(R21).
void fusedPitchRoll(const double* q, double& pitch, double& roll) {
    const double r20 = 2 * (q[1] * q[3] - q[0] * q[2]);
    const double r21 = 2 * (q[2] * q[3] + q[0] * q[1]);
    pitch = std::asin(std::clamp(-r20, -1.0, 1.0));
    roll = std::asin(std::clamp(r21, -1.0, 1.0));
}

// A processes.yaml copy whose state_estimator writes its calibration to `calib_file`.
std::string testConfig(const std::string& name, const std::string& calib_file) {
    const std::string dir = runDir() + "/" + name + "-cfg";
    std::filesystem::create_directories(dir);
    std::string cfg = readFile(sourceDir() + "/config/processes.yaml");
    const std::string key = "calibration_file: \"\"";
    const auto pos = cfg.find(key);
    if (pos == std::string::npos)
        throw std::runtime_error("processes.yaml: no calibration_file key");
    cfg.replace(pos, key.size(), "calibration_file: \"" + calib_file + "\"");
    const std::string path = dir + "/processes.yaml";
    std::ofstream(path) << cfg;
    return path;
}

std::string calibDir() {
    return runDir() + "/est-calibration";
}

struct Accuracy {
    double rms_pitch = 0, rms_roll = 0, max_pitch = 0, max_roll = 0;
    std::size_t n = 0;
};

// Estimate vs truth at the same instant (EST_STATE utime = SIM_TRUTH utime), over [t0, t1] s.
Accuracy accuracy(const std::vector<stride::est_state_t>& est,
                  const std::map<int64_t, stride::sim_truth_t>& truth, double t0, double t1) {
    Accuracy a;
    double sp = 0, sr = 0;
    for (const auto& e : est) {
        if (e.utime < t0 * 1e6 || e.utime > t1 * 1e6) continue;
        auto it = truth.find(e.utime);
        if (it == truth.end()) continue;
        double tp, tr;
        fusedPitchRoll(it->second.base_quat_wxyz, tp, tr);
        const double ep = std::abs(e.fused_pitch_rad - tp) * kDeg,
                     er = std::abs(e.fused_roll_rad - tr) * kDeg;
        sp += ep * ep;
        sr += er * er;
        a.max_pitch = std::max(a.max_pitch, ep);
        a.max_roll = std::max(a.max_roll, er);
        ++a.n;
    }
    if (a.n) {
        a.rms_pitch = std::sqrt(sp / a.n);
        a.rms_roll = std::sqrt(sr / a.n);
    }
    return a;
}

// EST_STATE's rate (config/processes.yaml state_estimator.rate_hz): a window of w seconds must
// match 99 % of its 500 w messages with SIM_TRUTH (zero matched samples would pass every bar).
constexpr double kEstRate_hz = 500.0;
void expectSamples(const Accuracy& a, double t0, double t1, const char* what) {
    EXPECT_GE(static_cast<double>(a.n), 0.99 * kEstRate_hz * (t1 - t0))
        << what << ": " << a.n << " estimates matched with the truth over " << t0 << " .. " << t1
        << " s";
}

// The estimator against the baseline complementary filter over the same samples: at most half
// the baseline's RMS and worst error on each axis (the estimator's reason to exist: bias
// estimation, the accelerometer trust band and the kinematic compensation), and within issue 3's
// absolute bars (0.5 deg RMS, 1.5 deg worst).
void expectBeatsBaseline(const Accuracy& a, const Accuracy& base) {
    ASSERT_EQ(a.n, base.n) << "estimator and baseline over different samples";
    EXPECT_LE(a.rms_pitch, 0.5 * base.rms_pitch);
    EXPECT_LE(a.rms_roll, 0.5 * base.rms_roll);
    EXPECT_LE(a.max_pitch, 0.5 * base.max_pitch);
    EXPECT_LE(a.max_roll, 0.5 * base.max_roll);
    EXPECT_LE(a.rms_pitch, 0.5);
    EXPECT_LE(a.rms_roll, 0.5);
    EXPECT_LE(a.max_pitch, 1.5);
    EXPECT_LE(a.max_roll, 1.5);
}

void printAccuracy(const char* what, const Accuracy& a) {
    std::printf(
        "  %-34s pitch RMS %.3f deg max %.3f deg | roll RMS %.3f deg max %.3f deg (%zu samples)\n",
        what, a.rms_pitch, a.max_pitch, a.rms_roll, a.max_roll, a.n);
}

void printCompute(const LogReader& log) {
    double p99 = 0, frac = 0, mean = 0;
    int n = 0;
    for (const auto& s : log.decode<stride::proc_status_t>("PROC_STATUS")) {
        if (s.process != "state_estimator" || s.compute_p99_us <= 0) continue;
        p99 = std::max(p99, s.compute_p99_us);
        frac = std::max(frac, s.compute_fraction);
        mean += s.compute_mean_us;
        ++n;
    }
    std::printf(
        "  state_estimator compute per tick (PROC_STATUS, %d reports): mean %.1f us, worst p99 "
        "%.1f us, "
        "worst p99 / period %.4f (period 2000 us)\n",
        n, n ? mean / n : 0.0, p99, frac);
}

std::string readCalibValue(const std::string& file, const std::string& key) {
    const std::string text = readFile(file);
    std::smatch m;
    if (std::regex_search(text, m, std::regex(key + ":\\s*([^#\\n]+)"))) return m[1];
    return "";
}

std::vector<double> numbers(const std::string& s) {
    std::vector<double> v;
    std::regex num("[-+0-9.eE]+");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), num); it != std::sregex_iterator();
         ++it)
        v.push_back(std::stod(it->str()));
    return v;
}

}  // namespace

TEST(Estimation, CalibrationsAndTiltAccuracy) {
    std::filesystem::create_directories(calibDir());
    const std::string calib = calibDir() + "/calibration.yaml";
    std::filesystem::remove(calib);
    auto run = runGroup("est-calib", "est_calib", {"CONFIG=" + testConfig("est-calib", calib)});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    LogReader log(run.logPath());
    const auto truth = truthByTime(log);
    const auto est = log.decode<stride::est_state_t>("EST_STATE");
    const auto base = log.decode<stride::est_state_t>("EST_STATE_BASELINE");
    ASSERT_GT(est.size(), 1000u);
    ASSERT_TRUE(std::filesystem::exists(calib)) << "no calibration written";
    std::printf("calibration file:\n%s", readFile(calib).c_str());

    // Gyro bias calibration (at rest, 0.5 .. 8.5 s) vs the true bias at its end.
    auto b = numbers(readCalibValue(calib, "gyro_bias_rad_s"));
    EXPECT_EQ(b.size(), 3u) << "no gyro bias calibration result";
    b.resize(3, 0.0);
    const auto& tb = truth.lower_bound(8'500'000)->second;
    for (int i = 0; i < 3; ++i) {
        const double err = std::abs(b[i] - tb.gyro_bias_rad_s[i]);
        std::printf("  gyro bias calibration axis %d: %.5f rad/s, true %.5f, error %.1f %%\n", i,
                    b[i], tb.gyro_bias_rad_s[i], 100 * err / std::abs(tb.gyro_bias_rad_s[i]));
        EXPECT_LT(err, 0.1 * std::abs(tb.gyro_bias_rad_s[i])) << "axis " << i;
    }

    // Orientation offset calibration (trunk held upright, 10 .. 14 s). The accelerometer bias of
    // the simulated IMU tilts gravity like a mounting error and no static calibration can tell them
    // apart, so the offset that matters is the one that makes the held-upright trunk read upright:
    // the estimated pitch/roll while held upright after the calibration (14.5 .. 15 s), before: 9.5
    // .. 10 s.
    const auto q = numbers(readCalibValue(calib, "imu_to_trunk_wxyz"));
    ASSERT_EQ(q.size(), 4u);
    const auto before = accuracy(est, truth, 12.0, 14.0);
    const auto after = accuracy(est, truth, 14.6, 15.0);
    printAccuracy("held upright, before offset calib", before);
    printAccuracy("held upright, after offset calib", after);
    expectSamples(before, 12.0, 14.0, "held upright, before");
    expectSamples(after, 14.6, 15.0, "held upright, after");
    EXPECT_LT(after.max_pitch, 0.2);
    EXPECT_LT(after.max_roll, 0.2);
    {
        // Pure mounting error (without the accelerometer bias), for the record.
        const auto& t = truth.lower_bound(12'000'000)->second;
        double bp, br, ip, ir;
        fusedPitchRoll(t.base_quat_wxyz, bp, br);
        fusedPitchRoll(t.imu_quat_wxyz, ip, ir);
        double cp, cr;
        const double qi[4] = {q[0], -q[1], -q[2], -q[3]};  // trunk -> IMU as a rotation
        fusedPitchRoll(qi, cp, cr);
        std::printf(
            "  IMU mounting (truth, without accel bias): pitch %.3f deg roll %.3f deg; calibrated "
            "(mounting + accel bias): pitch %.3f deg roll %.3f deg\n",
            (ip - bp) * kDeg, (ir - br) * kDeg, cp * kDeg, cr * kDeg);
    }

    // Tilt accuracy with the trunk moved through scripted tilts up to 0.4 rad (15 .. 36 s).
    const auto a = accuracy(est, truth, 15.0, 36.0);
    const auto ab = accuracy(base, truth, 15.0, 36.0);
    std::printf(
        "tilts up to 0.4 rad, gyro bias 0.02 rad/s class, MEMS noise (est_calib 15-36 s):\n");
    printAccuracy("this estimator", a);
    printAccuracy("baseline complementary filter", ab);
    expectSamples(a, 15.0, 36.0, "tilts");
    expectBeatsBaseline(a, ab);
    printCompute(log);
}

TEST(Estimation, GyroScaleCalibrations) {
    std::filesystem::create_directories(calibDir());
    const std::string calib = calibDir() + "/scale-calibration.yaml";
    std::filesystem::remove(calib);
    auto run =
        runGroup("est-scale", "est_gyro_scale", {"CONFIG=" + testConfig("est-scale", calib)});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    ASSERT_TRUE(std::filesystem::exists(calib)) << "no calibration written";
    std::printf("calibration file:\n%s", readFile(calib).c_str());
    const auto lo = numbers(readCalibValue(calib, "low_scale"));
    const auto hi = numbers(readCalibValue(calib, "high_scale"));
    const auto lt = numbers(readCalibValue(calib, "low_temperature_c"));
    const auto ht = numbers(readCalibValue(calib, "high_temperature_c"));
    ASSERT_EQ(lo.size(), 1u);
    ASSERT_EQ(hi.size(), 1u);
    // The simulated gyro reads 1.03 x the true rate at 25 C and 0.98 x at 45 C; the model's scale
    // is the correction true = s * raw, so s * injected should be 1.
    std::printf("  gyro scale low: %.5f at %.2f C (injected 1.03 -> error %.3f %%)\n", lo[0],
                lt.at(0), 100 * (lo[0] * 1.03 - 1));
    std::printf("  gyro scale high: %.5f at %.2f C (injected 0.98 -> error %.3f %%)\n", hi[0],
                ht.at(0), 100 * (hi[0] * 0.98 - 1));
    // Each calibration removes at least 90 % of the injected error (3 % and 2 %); the 1 % bound
    // this had passed a calibration that left half of the 2 % at 45 C.
    EXPECT_NEAR(lo[0] * 1.03, 1.0, 0.1 * 0.03);
    EXPECT_NEAR(hi[0] * 0.98, 1.0, 0.1 * 0.02);
    EXPECT_NEAR(lt.at(0), 25.0, 0.5);
    EXPECT_NEAR(ht.at(0), 45.0, 0.5);
}

namespace {
// The first SIM_CLOCK tick (utime) that is missing from the log or whose IMU or JOINT_STATE is
// (lost by lcm-logger); int64 max when none is.
int64_t firstLostInputUtime(const LogReader& log) {
    std::set<int64_t> imu_t, js_t;
    for (const auto& m : log.decode<stride::imu_t>("IMU")) imu_t.insert(m.utime);
    for (const auto& m : log.decode<stride::joint_state_t>("JOINT_STATE")) js_t.insert(m.utime);
    const auto clocks = log.decode<stride::sim_clock_t>("SIM_CLOCK");
    if (clocks.size() < 2) return 0;
    int64_t step_us = std::numeric_limits<int64_t>::max();
    for (std::size_t i = 1; i < clocks.size(); ++i)
        if (clocks[i].utime > clocks[i - 1].utime)
            step_us = std::min(step_us, clocks[i].utime - clocks[i - 1].utime);
    for (std::size_t i = 0; i < clocks.size(); ++i) {
        const int64_t t = clocks[i].utime;
        if (i > 0 && t - clocks[i - 1].utime > step_us)
            return clocks[i - 1].utime + step_us;  // this clock tick was lost
        if (!imu_t.count(t) || !js_t.count(t)) return t;
    }
    return std::numeric_limits<int64_t>::max();
}

}  // namespace

TEST(Estimation, StandingAccuracyBiasComAndReplay) {
    // A calibrated robot: this test makes its own calibration first (ctest may run the tests in
    // any order and in parallel, so it must not rely on CalibrationsAndTiltAccuracy's file).
    const std::string calib_dir = runDir() + "/est-stand-calibration";
    std::filesystem::create_directories(calib_dir);
    const std::string calib = calib_dir + "/calibration.yaml";
    std::filesystem::remove(calib);
    const std::string cfg = testConfig("est-stand", calib);
    auto calib_run = runGroup("est-stand-calib", "est_calib_static", {"CONFIG=" + cfg});
    ASSERT_EQ(calib_run.exit_code, 0) << readFile(calib_run.launcherLog());
    ASSERT_TRUE(std::filesystem::exists(calib)) << "no calibration written";
    auto run = runGroup("est-stand", "est_stand", {"CONFIG=" + cfg});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    LogReader log(run.logPath());
    // The replay below needs a log that kept every estimator input for a while: one whose
    // lcm-logger lost one in the first 2 s (rare since the logger runs SCHED_FIFO, see
    // config/groups/sim.yaml) is run again, at most twice.
    int64_t gap_utime = firstLostInputUtime(log);
    for (int again = 0; again < 2 && gap_utime < 2'000'000; ++again) {
        std::printf("  lcm-logger lost an estimator input within 2 s: running est_stand again\n");
        run = runGroup("est-stand", "est_stand", {"CONFIG=" + cfg});
        ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
        log = LogReader(run.logPath());
        gap_utime = firstLostInputUtime(log);
    }
    const auto truth = truthByTime(log);
    const auto est = log.decode<stride::est_state_t>("EST_STATE");
    const auto base = log.decode<stride::est_state_t>("EST_STATE_BASELINE");
    ASSERT_GT(est.size(), 1000u);
    std::printf("standing (est_stand, calibration %s):\n", "from est_calib_static");
    const auto a = accuracy(est, truth, 3.0, 12.0);
    const auto ab = accuracy(base, truth, 3.0, 12.0);
    printAccuracy("this estimator", a);
    printAccuracy("baseline complementary filter", ab);
    expectSamples(a, 3.0, 12.0, "standing");
    expectBeatsBaseline(a, ab);

    // Gyro bias within 10 % of the truth within 10 s of rest (the robot stands from t = 0).
    for (const auto& e : est) {
        if (e.utime < 10'000'000) continue;
        const auto& t = truth.at(e.utime);
        for (int i = 0; i < 3; ++i) {
            const double err = std::abs(e.gyro_bias_rad_s[i] - t.gyro_bias_rad_s[i]);
            std::printf("  gyro bias at t = 10 s, axis %d: est %.5f true %.5f error %.1f %%\n", i,
                        e.gyro_bias_rad_s[i], t.gyro_bias_rad_s[i],
                        100 * err / std::abs(t.gyro_bias_rad_s[i]));
            EXPECT_LT(err, 0.1 * std::abs(t.gyro_bias_rad_s[i])) << "axis " << i;
        }
        break;
    }

    // CoM relative to the support sole vs the truth, in the frame yawed with the trunk.
    const auto com = comErrorVsTruth(est, truth, 2.0, 1e9);
    ASSERT_GT(com.n, 100u);
    std::printf("  CoM vs truth (relative to the support sole): RMS %.2f mm, max %.2f mm\n",
                1e3 * com.rms_m, 1e3 * com.max_m);
    EXPECT_LE(com.max_m, 0.005);
    printCompute(log);

    // Replay: IMU, JOINT_STATE, GAIT_STATE and SIM_CLOCK of the live log into a fresh estimator
    // (--clock sim) in another network namespace; its EST_STATE must equal the live stream. A
    // datagram lcm-logger lost cannot be replayed (LoggerConfig::realtime_priority makes that rare,
    // not impossible): the comparison runs up to the first clock tick that is missing from the live
    // log or whose IMU or JOINT_STATE is (gap_utime, above), which must leave at least 1 s (500
    // ticks). A lost SIM_CLOCK matters as much as a lost input: the replayed estimator then ticks a
    // step late and its kinematic velocity sees another dt (CI once: 7 ticks unmatched, 3e-3 in
    // com_vel).
    if (gap_utime != std::numeric_limits<int64_t>::max())
        std::printf("  live log lacks an input at t = %.3f s: replay compared up to there\n",
                    gap_utime * 1e-6);
    const std::size_t est_before_gap = static_cast<std::size_t>(std::count_if(
        est.begin(), est.end(), [&](const stride::est_state_t& e) { return e.utime < gap_utime; }));
    ASSERT_GE(est_before_gap, 500u) << "lcm-logger lost an input within the first second";
    const std::string replay = run.dir + "/replay.lcmlog";
    const std::string cmd =
        sourceDir() + "/tools/netns/stride-netns bash -c '" + "lcm-logger -q -f " + replay +
        " & L=$!; " + binDir() + "/stride-state-estimator --config " + cfg + " --robot " +
        sourceDir() + "/config/robots/kid --clock sim > " + run.dir +
        "/replay-estimator.out 2>&1 & E=$!; sleep 1.5; " +
        "lcm-logplayer -s 1 -e \"^(IMU|JOINT_STATE|GAIT_STATE|SIM_CLOCK)$\" " + run.logPath() +
        "; sleep 1; kill -INT $E; wait $E; kill -INT $L; wait $L'";
    ASSERT_EQ(shell(cmd), 0) << readFile(run.dir + "/replay-estimator.out");
    LogReader rlog(replay);
    const auto rest = rlog.decode<stride::est_state_t>("EST_STATE");
    std::map<int64_t, const stride::est_state_t*> live;
    for (const auto& e : est) live[e.utime] = &e;
    double max_diff = 0;
    std::string max_field;
    int64_t max_utime = 0;
    std::size_t matched = 0;
    for (const auto& r : rest) {
        if (r.utime >= gap_utime) break;
        auto it = live.find(r.utime);
        if (it == live.end()) continue;
        const auto& l = *it->second;
        ++matched;
        auto diff = [&](const char* field, const double* x, const double* y, int k) {
            for (int i = 0; i < k; ++i) {
                const double d = std::abs(x[i] - y[i]);
                if (d > max_diff) {
                    max_diff = d;
                    max_field = std::string(field) + "[" + std::to_string(i) + "]";
                    max_utime = r.utime;
                }
            }
        };
        diff("quat_wxyz", r.quat_wxyz, l.quat_wxyz, 4);
        diff("fused_pitch_rad", &r.fused_pitch_rad, &l.fused_pitch_rad, 1);
        diff("fused_roll_rad", &r.fused_roll_rad, &l.fused_roll_rad, 1);
        diff("fused_yaw_rad", &r.fused_yaw_rad, &l.fused_yaw_rad, 1);
        diff("angular_velocity_rad_s", r.angular_velocity_rad_s, l.angular_velocity_rad_s, 3);
        diff("gyro_bias_rad_s", r.gyro_bias_rad_s, l.gyro_bias_rad_s, 3);
        diff("com_pos_m", r.com_pos_m, l.com_pos_m, 3);
        diff("com_vel_m_s", r.com_vel_m_s, l.com_vel_m_s, 3);
        diff("dcm_m", r.dcm_m, l.dcm_m, 3);
        EXPECT_EQ(r.source_utime, l.source_utime);
        EXPECT_EQ(r.support_foot, l.support_foot);
    }
    std::printf("  replay: %zu of %zu live EST_STATE messages reproduced, max difference %.3g\n",
                matched, est_before_gap, max_diff);
    if (max_diff > 0)
        std::printf("  largest difference in %s at utime %lld\n", max_field.c_str(),
                    static_cast<long long>(max_utime));
    // The live stream runs on while the group shuts down (ticks after the logged clock ends).
    EXPECT_GE(matched, est_before_gap * 98 / 100);
    EXPECT_LE(max_diff, 1e-9);
}
