// stride-plot.sh on a small synthetic log (every plotted channel, or only some), stride-truth-csv
// fused angles, stride-bench-report figures, stride-push argument checks.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "stride/logexport/lcmlog.hpp"

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kJoints = {
    "left_hip_yaw",        "left_hip_roll",      "left_hip_pitch",    "left_knee_pitch",
    "left_ankle_pitch",    "left_ankle_roll",    "right_hip_yaw",     "right_hip_roll",
    "right_hip_pitch",     "right_knee_pitch",   "right_ankle_pitch", "right_ankle_roll",
    "left_shoulder_pitch", "left_shoulder_roll", "left_elbow_pitch",  "right_shoulder_pitch",
    "right_shoulder_roll", "right_elbow_pitch"};

struct Result {
    int code = -1;
    std::string out;
};

Result run(const std::string& cmd) {
    Result r;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int st = pclose(p);
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return r;
}

std::string tool(const std::string& name) {
    return std::string(STRIDE_TOOLS_BIN) + "/" + name;
}
std::string plotScript() {
    return std::string(STRIDE_SOURCE_DIR) + "/tools/plot/stride-plot.sh";
}
bool haveGnuplot() {
    return run("command -v gnuplot").code == 0;
}

class TmpDir {
  public:
    TmpDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() /
                ("stride_tools_plot_" + std::string(info->name()) + "_" + std::to_string(getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TmpDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

template <class T>
void put(stride::logexport::LogWriter& w, int64_t log_us, const std::string& ch, const T& m) {
    std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
    ASSERT_GE(m.encode(buf.data(), 0, static_cast<int>(buf.size())), 0);
    w.write(log_us, ch, buf.data(), buf.size());
}

// Quaternion (w, x, y, z) of a rotation by `a` about the y axis (positive fused pitch = nose
// down, same sign as the rotation about y for a pure pitch).
void quatY(double a, double* q) {
    q[0] = std::cos(a / 2);
    q[1] = 0;
    q[2] = std::sin(a / 2);
    q[3] = 0;
}

struct LogSpec {
    bool truth = true, est = true, gait = true, joints = true, status = true, clock = true,
         servo = true;
    bool feedback = true;  // GAIT_STATE carries the fused angle feedback (walking_control.feedback)
    double seconds = 2.0;
    double wall_per_sim = 2.0;  // log time advances this much per simulated second (RTF 0.5)
    int64_t latency_us = 3000;  // SERVO_CMD utime - source_utime
};

// A small synthetic run: 1 kHz truth/clock/servo, 500 Hz estimate, 200 Hz gait/joint commands,
// 1 Hz status of two processes. A slow sway so every plot has something to draw.
void writeLog(const fs::path& path, const LogSpec& s) {
    stride::logexport::LogWriter w(path.string());
    const int64_t log0 = 1'700'000'000'000'000;
    const int steps = static_cast<int>(s.seconds * 1000);
    for (int k = 0; k <= steps; ++k) {
        const int64_t ut = k * 1000;
        const double t = ut * 1e-6;
        const int64_t lt = log0 + static_cast<int64_t>(ut * s.wall_per_sim);
        const double sway = 0.02 * std::sin(2 * M_PI * t);
        if (s.clock) {
            stride::sim_clock_t c{};
            c.utime = ut;
            c.step = k;
            c.lockstep = true;
            c.real_time_factor = 1.0 / s.wall_per_sim;
            put(w, lt, "SIM_CLOCK", c);
        }
        if (s.truth) {
            stride::sim_truth_t m{};
            m.utime = ut;
            quatY(0.05 + sway, m.base_quat_wxyz);
            quatY(0.06 + sway, m.imu_quat_wxyz);
            m.com_pos_m[0] = sway;
            m.com_pos_m[2] = 0.43;
            m.com_vel_m_s[0] = 0.02 * 2 * M_PI * std::cos(2 * M_PI * t);
            for (int f = 0; f < 2; ++f) {
                m.foot_pos_m[f][0] = 0.1 * std::floor(t * 2 + f * 0.5);
                m.foot_pos_m[f][1] = f == 0 ? 0.066 : -0.066;
                m.contact[f] = ((k / 250) % 2 == f) || k < 250;
                m.contact_force_n[f][2] = m.contact[f] ? 15.0 : 0.0;
                m.cop_m[f][0] = m.contact[f] ? m.foot_pos_m[f][0] + sway : 0.0;
                m.cop_m[f][1] = m.contact[f] ? m.foot_pos_m[f][1] : 0.0;
            }
            put(w, lt, "SIM_TRUTH", m);
        }
        if (s.servo) {
            stride::servo_cmd_t m{};
            m.utime = ut;
            m.source_utime = std::max<int64_t>(1, ut - s.latency_us);
            m.num_joints = static_cast<int>(kJoints.size());
            m.name = kJoints;
            m.position_rad.assign(kJoints.size(), 0.0);
            m.p_gain.assign(kJoints.size(), 32.0);
            m.torque_enabled = true;
            m.mode.assign(kJoints.size(), stride::servo_cmd_t::MODE_POSITION);
            m.torque_nm.assign(kJoints.size(), 0.0);
            m.damping_nm_s_rad.assign(kJoints.size(), 0.0);
            put(w, lt, "SERVO_CMD", m);
        }
        if (s.est && k % 2 == 0) {
            stride::est_state_t m{};
            m.utime = ut;
            m.source_utime = ut;
            quatY(0.05 + sway, m.quat_wxyz);
            m.fused_pitch_rad = 0.05 + sway + 0.001;
            m.fused_hemi = true;
            m.com_pos_m[0] = sway;
            m.dcm_m[0] = 1.2 * sway;
            put(w, lt, "EST_STATE", m);
        }
        if (k % 5 == 0) {
            if (s.gait) {
                stride::gait_state_t m{};
                m.utime = ut;
                m.controller = "cpg";
                m.walking = true;
                m.phase_rad = std::remainder(2 * M_PI * 2 * t, 2 * M_PI);
                m.gait_frequency_hz = 2.0;
                m.support_coeff_left = 0.5 + 0.5 * std::sin(m.phase_rad);
                m.support_coeff_right = 1 - m.support_coeff_left;
                if (s.feedback) {
                    m.fused_dev_rad[1] = 0.02 * std::sin(t);
                    m.p_feed[1] = 0.5 * m.fused_dev_rad[1];
                    m.timing_freq_delta_hz = 0.1 * std::cos(t);
                    m.num_actions = 3;
                    m.action_name = {"arm_angle_lat", "hip_angle_sag", "com_shift_sag"};
                    m.action_value = {0.0, 0.1 * m.fused_dev_rad[1], 0.0};  // one ever nonzero
                }
                put(w, lt, "GAIT_STATE", m);
            }
            if (s.joints) {
                stride::joint_cmd_t c{};
                c.utime = ut;
                c.source_utime = ut;
                c.num_joints = static_cast<int>(kJoints.size());
                c.name = kJoints;
                c.position_rad.assign(kJoints.size(), sway);
                c.velocity_rad_s.assign(kJoints.size(), 0.0);
                c.acceleration_rad_s2.assign(kJoints.size(), 0.0);
                c.feedforward_torque_nm.assign(kJoints.size(), 0.0);
                c.compliance.assign(kJoints.size(), 1.0);
                c.stiffness_nm_rad.assign(kJoints.size(), 0.0);
                c.damping_nm_s_rad.assign(kJoints.size(), 0.0);
                put(w, lt, "JOINT_CMD", c);
                stride::joint_state_t st{};
                st.utime = ut;
                // A different order than the command: the plot must match joints by name.
                st.num_joints = static_cast<int>(kJoints.size());
                st.name.assign(kJoints.rbegin(), kJoints.rend());
                st.position_rad.assign(kJoints.size(), 0.9 * sway);
                st.velocity_rad_s.assign(kJoints.size(), 0.0);
                st.torque_nm.assign(kJoints.size(), 0.0);
                st.command_torque_nm.assign(kJoints.size(), 0.0);
                st.torque_saturated.assign(kJoints.size(), false);
                put(w, lt, "JOINT_STATE", st);
            }
        }
        if (s.status && k > 0 && k % 500 == 0) {
            for (const char* p : {"sim", "walking_control"}) {
                stride::proc_status_t m{};
                m.utime = ut;
                m.process = p;
                m.clock = "sim";
                m.rate_target_hz = std::string(p) == "sim" ? 1000 : 200;
                m.rate_achieved_hz = m.rate_target_hz;
                m.jitter_p50_us = 10;
                m.jitter_p99_us = 40;
                m.jitter_max_us = 50;
                m.compute_mean_us = 100;
                m.compute_p99_us = 150;
                m.compute_max_us = 200;
                m.compute_fraction = m.compute_p99_us * m.rate_target_hz * 1e-6;
                m.ticks = k;
                m.state = "ok";
                put(w, lt, "PROC_STATUS", m);
            }
        }
    }
}

const std::vector<std::string> kAllPlots = {"fused_angles",     "zmp_cop",  "com_dcm",
                                            "footsteps",        "gait",     "leg_joints",
                                            "compute_fraction", "feedback", "feet_at_impact"};

std::vector<std::string> pngs(const fs::path& dir) {
    std::vector<std::string> v;
    if (!fs::exists(dir)) return v;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".png") v.push_back(e.path().stem().string());
    std::sort(v.begin(), v.end());
    return v;
}

std::string env() {
    return "STRIDE_BIN=" + std::string(STRIDE_TOOLS_BIN) + " ";
}

}  // namespace

TEST(StridePlot, DrawsEveryPlotIntoTheRunsPlotsFolder) {
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    TmpDir tmp;
    writeLog(tmp.path() / "log.lcmlog", LogSpec{});
    const auto r = run(env() + plotScript() + " " + tmp.path().string());
    ASSERT_EQ(r.code, 0) << r.out;
    const fs::path plots = tmp.path() / "plots";
    auto want = kAllPlots;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(pngs(plots), want) << r.out;
    for (const auto& p : kAllPlots) {
        const auto f = plots / (p + ".png");
        ASSERT_TRUE(fs::exists(f)) << f;
        EXPECT_GT(fs::file_size(f), 2000u) << f << " looks empty";
        std::ifstream in(f, std::ios::binary);
        char sig[8] = {};
        in.read(sig, 8);
        EXPECT_EQ(std::string(sig + 1, 3), "PNG") << f;
    }
    // A kid-robot log: every plot but the steering-paper controller's (HZD_STATE), which says why.
    std::string rest = r.out;
    for (const std::string known : {"skipped hzd_zmp", "skipped:\n  hzd_zmp"}) {
        const auto at = rest.find(known);
        ASSERT_NE(at, std::string::npos) << r.out;
        rest.erase(at, known.size());
    }
    EXPECT_EQ(rest.find("skipped"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(plots / "csv")) << "CSV exports are removed without --keep-csv";
}

TEST(StridePlot, KeepCsvAndOutFolderForALogFile) {
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    TmpDir tmp;
    writeLog(tmp.path() / "x.lcmlog", LogSpec{});
    const fs::path out = tmp.path() / "elsewhere";
    const auto r = run(env() + plotScript() + " " + (tmp.path() / "x.lcmlog").string() + " --out " +
                       out.string() + " --keep-csv");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(pngs(out).size(), kAllPlots.size()) << r.out;
    EXPECT_TRUE(fs::exists(out / "csv" / "truth_fused.csv"));
    EXPECT_TRUE(fs::exists(out / "csv" / "SIM_TRUTH.csv"));
    EXPECT_FALSE(fs::exists(tmp.path() / "plots"));
}

TEST(StridePlot, SkipsPlotsWhoseChannelsAreAbsent) {
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    TmpDir tmp;
    LogSpec s;
    s.truth = s.gait = s.joints = false;  // EST_STATE, PROC_STATUS, SIM_CLOCK, SERVO_CMD only
    writeLog(tmp.path() / "log.lcmlog", s);
    const auto r = run(env() + plotScript() + " " + tmp.path().string());
    ASSERT_EQ(r.code, 0) << r.out;
    const std::vector<std::string> want = {"com_dcm", "compute_fraction", "fused_angles"};
    EXPECT_EQ(pngs(tmp.path() / "plots"), want) << r.out;
    for (const char* p : {"zmp_cop", "footsteps", "gait", "leg_joints", "feet_at_impact"})
        EXPECT_NE(r.out.find(std::string("skipped ") + p), std::string::npos) << p << "\n" << r.out;
}

TEST(StridePlot, FeedbackPlotOnlyWhenTheFeedbackRan) {
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    TmpDir tmp;
    LogSpec s;
    s.feedback = false;  // walking_control.feedback off: GAIT_STATE without activations
    writeLog(tmp.path() / "log.lcmlog", s);
    const auto r = run(env() + plotScript() + " " + tmp.path().string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("skipped feedback"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(tmp.path() / "plots" / "gait.png"));
    EXPECT_FALSE(fs::exists(tmp.path() / "plots" / "feedback.png"));
}

TEST(StridePlot, FailsClearlyWithoutALog) {
    TmpDir tmp;
    auto r = run(env() + plotScript() + " " + (tmp.path() / "nothing").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.out.find("no log"), std::string::npos) << r.out;
    r = run(env() + plotScript() + " " + tmp.path().string() + " --bogus");
    EXPECT_EQ(r.code, 2) << r.out;
}

TEST(TruthCsv, ConvertsSimTruthQuaternionsToFusedAngles) {
    TmpDir tmp;
    LogSpec s;
    s.seconds = 0.01;
    writeLog(tmp.path() / "log.lcmlog", s);
    const auto csv = tmp.path() / "t.csv";
    const auto r = run(tool("stride-truth-csv") + " " + (tmp.path() / "log.lcmlog").string() +
                       " --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream in(csv);
    std::string header, row;
    std::getline(in, header);
    EXPECT_EQ(header,
              "log_utime,utime,base_fused_yaw_rad,base_fused_pitch_rad,base_fused_roll_rad,"
              "base_hemi,imu_fused_pitch_rad,imu_fused_roll_rad");
    int rows = 0;
    while (std::getline(in, row)) {
        std::vector<double> v;
        std::stringstream ss(row);
        std::string c;
        while (std::getline(ss, c, ',')) v.push_back(std::stod(c));
        ASSERT_EQ(v.size(), 8u) << row;
        const double t = v[1] * 1e-6;
        const double sway = 0.02 * std::sin(2 * M_PI * t);
        // A pure rotation about y by a: fused pitch a, roll 0, yaw 0, upper hemisphere.
        EXPECT_NEAR(v[3], 0.05 + sway, 1e-7) << row;
        EXPECT_NEAR(v[4], 0.0, 1e-9);
        EXPECT_NEAR(v[2], 0.0, 1e-9);
        EXPECT_EQ(v[5], 1.0);
        EXPECT_NEAR(v[6], 0.06 + sway, 1e-7);
        ++rows;
    }
    EXPECT_EQ(rows, 11);
}

// --impacts: one row per touchdown after >= 50 ms in the air (the synthetic feet alternate every
// 0.25 s after both stand for 0.25 s: left lands at 0.5, 1.0, 1.5, 2.0 s, right at 0.75, 1.25,
// 1.75 s), with the sole's corners and q0 of eq. (39) (feet straight: 0).
TEST(TruthCsv, ImpactsOneRowPerTouchdownWithTheSoleCorners) {
    TmpDir tmp;
    writeLog(tmp.path() / "log.lcmlog", LogSpec{});
    const auto csv = tmp.path() / "i.csv";
    const auto r = run(tool("stride-truth-csv") + " " + (tmp.path() / "log.lcmlog").string() +
                       " --impacts --foot-size 0.2 0.1 --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream in(csv);
    std::string header, row;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("utime,foot,x_m,y_m,yaw_rad,other_yaw_rad,q0_rad,c1x_m,c1y_m", 0), 0u);
    std::vector<std::pair<int64_t, int>> got;
    while (std::getline(in, row)) {
        std::vector<double> v;
        std::stringstream ss(row);
        std::string c;
        while (std::getline(ss, c, ',')) v.push_back(std::stod(c));
        ASSERT_EQ(v.size(), 15u) << row;
        const int f = static_cast<int>(v[1]);
        got.emplace_back(static_cast<int64_t>(v[0]), f);
        const double t = v[0] * 1e-6;
        EXPECT_NEAR(v[2], 0.1 * std::floor(t * 2 + f * 0.5), 1e-9) << row;
        EXPECT_NEAR(v[3], f == 0 ? 0.066 : -0.066, 1e-9);
        EXPECT_NEAR(v[6], 0.0, 1e-12);
        // Corners rear-right, front-right, front-left, rear-left of the 0.2 x 0.1 sole.
        EXPECT_NEAR(v[7], v[2] - 0.1, 1e-9);
        EXPECT_NEAR(v[8], v[3] - 0.05, 1e-9);
        EXPECT_NEAR(v[11], v[2] + 0.1, 1e-9);
        EXPECT_NEAR(v[12], v[3] + 0.05, 1e-9);
    }
    const std::vector<std::pair<int64_t, int>> want = {{500000, 0},  {750000, 1},  {1000000, 0},
                                                       {1250000, 1}, {1500000, 0}, {1750000, 1},
                                                       {2000000, 0}};
    EXPECT_EQ(got, want);
}

TEST(TruthCsv, NoSimTruthIsAnError) {
    TmpDir tmp;
    LogSpec s;
    s.truth = false;
    s.seconds = 0.01;
    writeLog(tmp.path() / "log.lcmlog", s);
    const auto r = run(tool("stride-truth-csv") + " " + (tmp.path() / "log.lcmlog").string() +
                       " --out " + (tmp.path() / "t.csv").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.out.find("no SIM_TRUTH"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(tmp.path() / "t.csv"));
}

TEST(BenchReport, RealTimeFactorComputeFractionsAndLatency) {
    TmpDir tmp;
    LogSpec s;
    s.seconds = 3.0;
    s.wall_per_sim = 2.0;
    s.latency_us = 3000;
    writeLog(tmp.path() / "log.lcmlog", s);
    const auto r = run(tool("stride-bench-report") + " " + (tmp.path() / "log.lcmlog").string() +
                       " --wall-s 12 --skip-s 0");
    ASSERT_EQ(r.code, 0) << r.out;
    // 3 simulated s in 6 s of log; 3 / 12 around the run; SIM_CLOCK says 0.5.
    EXPECT_NE(r.out.find("RTF, SIM_CLOCK span in the log      0.500"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RTF, around the whole run           0.250"), std::string::npos) << r.out;
    const auto rtf = r.out.find("SIM_CLOCK real_time_factor");
    ASSERT_NE(rtf, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("p50 0.500", rtf), r.out.find("p50", rtf)) << r.out;
    // sim: p99 150 us of a 1 ms period; walking_control: of 5 ms.
    EXPECT_NE(r.out.find("0.1500"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0.0300"), std::string::npos) << r.out;
    // SERVO_CMD latency: 3000 us everywhere (but the first 3 ms, clamped to source 1).
    const auto pos = r.out.find("IMU -> SERVO_CMD (sensor-to-servo)");
    ASSERT_NE(pos, std::string::npos) << r.out;
    std::stringstream line(r.out.substr(pos + 34));
    double p50 = 0, p99 = 0;
    line >> p50 >> p99;
    EXPECT_EQ(p50, 3000);
    EXPECT_EQ(p99, 3000);
}

TEST(BenchReport, MissingLogIsAnError) {
    const auto r = run(tool("stride-bench-report") + " /nonexistent/log.lcmlog");
    EXPECT_NE(r.code, 0);
}

TEST(StridePush, BuildsCommandsAndRejectsBadArguments) {
    const std::string p = tool("stride-push") + " --dry-run ";
    auto r = run(p + "--force-n 10,0,0 --point 0,0,0.1 --duration 0.2");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("PUSH trunk force (10, 0, 0) N at (0, 0, 0.1) m for 0.2 s"),
              std::string::npos)
        << r.out;
    r = run(p + "--terrain 0.02,0.5");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("TERRAIN step 0.02 m at x = 0.5 m, slope 0 rad"), std::string::npos);
    for (const char* ok : {"--reset", "--pause", "--resume"}) EXPECT_EQ(run(p + ok).code, 0) << ok;
    for (const char* bad : {"", "--force-n 1,2", "--force-n 1,2,x", "--force-n 1,2,nan",
                            "--force-n 1,2,3 --duration 0", "--force-n 1,2,3 --duration 100",
                            "--force-n 1,2,3 --reset", "--pause --resume", "--terrain 1",
                            "--force-n 1,2,3 --point 1,2"}) {
        r = run(p + bad);
        EXPECT_NE(r.code, 0) << "'" << bad << "' accepted: " << r.out;
    }
}

TEST(DemoAndBenchScripts, FailClearlyWithoutABuildOrOnBadArguments) {
    TmpDir tmp;
    const std::string root = STRIDE_SOURCE_DIR;
    const std::string nobuild = "STRIDE_BUILD_DIR=" + tmp.path().string() + " ";
    auto r = run(nobuild + root + "/tools/demo/run-demo.sh --out " + (tmp.path() / "run").string());
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("is missing: build first"), std::string::npos) << r.out;
    EXPECT_EQ(run(root + "/tools/demo/run-demo.sh --bogus").code, 2);
    EXPECT_EQ(run(root + "/tools/demo/run-demo.sh --duration x").code, 2);

    r = run(nobuild + root + "/tools/bench/run-bench.sh --system-only");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("the process group is not built"), std::string::npos) << r.out;
    r = run(nobuild + root + "/tools/bench/run-bench.sh --kernels-only");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("no bench_* executable"), std::string::npos) << r.out;
    EXPECT_EQ(run(root + "/tools/bench/run-bench.sh --repetitions 0").code, 2);
}
