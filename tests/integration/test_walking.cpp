// Open-loop omnidirectional walking in the lockstep simulator through the real process group
// (issue 4): forward, backward, sideways both ways, turning both ways and an omnidirectional mix,
// none falling, with a table of commanded vs achieved velocity (SIM_TRUTH); joint tracking error
// with the actuator control scheme (eq. 3 + feed-forward torques) on vs off.
//
// The walking time per scenario is STRIDE_WALK_DURATION_S (default 10 s, to keep the suite within
// its time budget); the shipped config/scenarios/walk_*.yaml files are the 60 s versions of the
// same scripts.

#include <gtest/gtest.h>

#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "harness.hpp"
#include "truth_compare.hpp"

using namespace stride::testing;

namespace {

double walkDuration() {
    const char* e = std::getenv("STRIDE_WALK_DURATION_S");
    return e ? std::atof(e) : 10.0;
}

constexpr double kStand = 2.0, kAfter = 4.0;

struct Segment {
    double vx, vy, wz;
};

// Run folder name of a scenario; STRIDE_WALK_RUN_TAG keeps those of concurrent invocations apart.
std::string runName(const std::string& name) {
    const char* tag = std::getenv("STRIDE_WALK_RUN_TAG");
    return tag ? name + "-" + tag : name;
}

// Writes a scenario: stand kStand s, the segments in equal parts of `walk_s`, stop, stand.
std::string writeScenario(const std::string& name, const std::vector<Segment>& segs,
                          double walk_s) {
    std::filesystem::create_directories(runDir());
    const std::string path = runDir() + "/" + name + ".scenario.yaml";
    std::ofstream f(path);
    f << "name: " << name << "\nduration_s: " << kStand + walk_s + kAfter << "\nevents:\n";
    for (std::size_t i = 0; i < segs.size(); ++i)
        f << "  - {t: " << kStand + walk_s * i / segs.size() << ", walk: {vx_m_s: " << segs[i].vx
          << ", vy_m_s: " << segs[i].vy << ", wz_rad_s: " << segs[i].wz << "}}\n";
    f << "  - {t: " << kStand + walk_s << ", stop: {}}\n";
    return path;
}

// config/processes.yaml with the actuator control scheme switched off.
std::string writeConfigWithoutFeedforward() {
    std::string s = readFile(sourceDir() + "/config/processes.yaml");
    for (const std::string key : {"use_feedforward: true", "feedforward_torques: true"}) {
        const auto at = s.find(key);
        if (at == std::string::npos) throw std::runtime_error("processes.yaml lacks '" + key + "'");
        s.replace(at, key.size(), key.substr(0, key.find(':')) + ": false");
    }
    const std::string path = runDir() + "/processes-no-feedforward.yaml";
    std::ofstream(path) << s;
    return path;
}

double yawOf(const double q[4]) {
    return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

struct Achieved {
    double vx = 0, vy = 0, wz = 0;  // trunk-heading frame, window average
    bool fell = false;
    double fell_at_s = -1;
    double min_height_m = 1e9;
};

// Average velocity over [t0, t1] of simulated time: displacement increments rotated into the
// trunk's heading, and the unwrapped yaw change.
Achieved achieved(const std::vector<stride::sim_truth_t>& truth, double t0, double t1) {
    Achieved a;
    double dx = 0, dy = 0, dyaw = 0;
    const stride::sim_truth_t* prev = nullptr;
    for (const auto& t : truth) {
        const double ts = t.utime * 1e-6;
        if (t.fallen && !a.fell) {
            a.fell = true;
            a.fell_at_s = ts;
        }
        if (ts < t0 || ts > t1) continue;
        a.min_height_m = std::min(a.min_height_m, t.base_pos_m[2]);
        if (prev) {
            const double yaw = yawOf(prev->base_quat_wxyz);
            const double ex = t.base_pos_m[0] - prev->base_pos_m[0];
            const double ey = t.base_pos_m[1] - prev->base_pos_m[1];
            dx += std::cos(yaw) * ex + std::sin(yaw) * ey;
            dy += -std::sin(yaw) * ex + std::cos(yaw) * ey;
            dyaw += std::remainder(yawOf(t.base_quat_wxyz) - yaw, 2.0 * M_PI);
        }
        prev = &t;
    }
    const double T = t1 - t0;
    a.vx = dx / T;
    a.vy = dy / T;
    a.wz = dyaw / T;
    return a;
}

// RMS of commanded (latest JOINT_CMD) minus measured (JOINT_STATE) leg joint positions over
// [t0, t1].
double trackingRms(const LogReader& log, double t0, double t1) {
    const auto cmds = log.decode<stride::joint_cmd_t>("JOINT_CMD");
    const auto states = log.decode<stride::joint_state_t>("JOINT_STATE");
    std::size_t c = 0;
    double sum = 0;
    long n = 0;
    for (const auto& s : states) {
        const double ts = s.utime * 1e-6;
        while (c + 1 < cmds.size() && cmds[c + 1].utime <= s.utime) ++c;
        if (ts < t0 || ts > t1 || cmds.empty() || cmds[c].utime > s.utime) continue;
        for (int j = 0; j < 12 && j < s.num_joints && j < cmds[c].num_joints; ++j) {
            const double e = cmds[c].position_rad[j] - s.position_rad[j];
            sum += e * e;
            ++n;
        }
    }
    return n ? std::sqrt(sum / n) : NAN;
}

// The estimator's kinematic CoM while walking vs SIM_TRUTH (issue 3: <= 15 mm walking), over the
// walk and the stop.
void checkComWhileWalking(const LogReader& log, const std::string& name, double t0, double t1) {
    const auto com =
        comErrorVsTruth(log.decode<stride::est_state_t>("EST_STATE"), truthByTime(log), t0, t1);
    std::printf(
        "%s: estimated CoM vs truth while walking (t = [%.1f, %.1f] s): RMS %.2f mm, max "
        "%.2f mm (%zu samples)\n",
        name.c_str(), t0, t1, 1e3 * com.rms_m, 1e3 * com.max_m, com.n);
    std::ofstream(runDir() + "/" + name + "_com.txt")
        << "com_rms_m " << com.rms_m << "\ncom_max_m " << com.max_m << "\n";
    EXPECT_GT(com.n, 1000u) << name;
    EXPECT_LE(com.max_m, 0.015) << name << ": CoM estimate off while walking";
}

double computeFraction(const LogReader& log, const std::string& process, double* mean_us) {
    double f = 0, m = 0;
    int n = 0;
    for (const auto& s : log.decode<stride::proc_status_t>("PROC_STATUS"))
        if (s.process == process && s.ticks > 0) {
            f = std::max(f, s.compute_fraction);
            m += s.compute_mean_us;
            ++n;
        }
    if (mean_us) *mean_us = n ? m / n : 0;
    return f;
}

struct Row {
    std::string name;
    Segment cmd;
    Achieved got;
};

std::vector<Row>& table() {
    static std::vector<Row> rows;
    return rows;
}

void printTable() {
    std::ostringstream os;
    os << "\nOpen-loop walking, " << walkDuration()
       << " s per scenario: commanded vs achieved (SIM_TRUTH, heading frame, steady window)\n";
    os << "scenario        cmd vx   vy     wz   | got vx   vy     wz    | fell\n";
    char buf[256];
    for (const auto& r : table()) {
        std::snprintf(buf, sizeof buf, "%-14s %6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f | %s\n",
                      r.name.c_str(), r.cmd.vx, r.cmd.vy, r.cmd.wz, r.got.vx, r.got.vy, r.got.wz,
                      r.got.fell ? "FELL" : "no");
        os << buf;
    }
    std::printf("%s", os.str().c_str());
    std::ofstream(runDir() + "/walking_table.txt") << os.str();
}

// Runs one walking scenario; returns the log (for more checks) and records its table row.
std::unique_ptr<LogReader> walk(const std::string& name, const std::vector<Segment>& segs,
                                const std::vector<std::string>& sets = {}, bool record = true,
                                Achieved* whole_out = nullptr) {
    // At least 3 s per command segment, so that the limited gait command settles.
    const double D = std::max(walkDuration(), 3.0 * segs.size());
    const std::string dir = runName(name);
    const auto scen = writeScenario(dir, segs, D);
    auto run = runGroup(dir, scen, sets);
    EXPECT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    auto log = std::make_unique<LogReader>(run.logPath());
    const auto truth = log->decode<stride::sim_truth_t>("SIM_TRUTH");
    EXPECT_GT(truth.size(), 1000u);
    // Steady window: the last segment, after the command has ramped up.
    const double seg = D / segs.size();
    const double t1 = kStand + D;
    const double t0 = t1 - seg + std::min(3.0, 0.4 * seg);
    Row r{name, segs.back(), achieved(truth, t0, t1)};
    // Falling anywhere in the run counts, including the stop and the standing afterwards.
    const Achieved whole = achieved(truth, 0.0, kStand + D + kAfter);
    r.got.fell = whole.fell;
    if (whole_out) *whole_out = whole;
    if (!record) return log;  // a comparison run: may fall
    table().push_back(r);
    EXPECT_FALSE(whole.fell) << name << ": fell at t = " << whole.fell_at_s << " s";
    EXPECT_GT(whole.min_height_m, 0.3) << name << ": trunk dropped";
    return log;
}

}  // namespace

class Walking : public ::testing::Test {
  protected:
    static void TearDownTestSuite() { printTable(); }
};

TEST_F(Walking, ForwardWithAndWithoutActuatorControlScheme) {
    const double D = walkDuration();
    auto on = walk("walk_forward", {{0.15, 0, 0}});
    const double t0 = kStand + std::min(3.0, 0.4 * D), t1 = kStand + D;
    const double rms_on = trackingRms(*on, t0, t1);
    EXPECT_GT(table().back().got.vx, 0.07);
    checkComWhileWalking(*on, "walk_forward", kStand, kStand + D + 1.0);
    double mean_us = 0;
    const double frac = computeFraction(*on, "walking_control", &mean_us);
    std::printf("walking_control: compute p99 / period max %.4f, mean %.1f us per tick\n", frac,
                mean_us);

    Achieved off_whole;
    auto off = walk("walk_forward_no_ff", {{0.15, 0, 0}},
                    {"CONFIG=" + writeConfigWithoutFeedforward()}, false, &off_whole);
    // Without the scheme the robot may fall: compare both runs over the same window before that.
    double t0c = t0, t1c = t1;
    if (off_whole.fell) {
        t0c = kStand + 0.5;
        t1c = std::min(t1, off_whole.fell_at_s - 0.5);
        std::printf("without the actuator control scheme the robot fell at t = %.2f s\n",
                    off_whole.fell_at_s);
    }
    ASSERT_GT(t1c, t0c + 1.5) << "too short a window to compare tracking";
    const double rms_on_c = trackingRms(*on, t0c, t1c);
    const double rms_off = trackingRms(*off, t0c, t1c);
    std::printf("tracking compared over t = [%.2f, %.2f] s\n", t0c, t1c);
    std::printf(
        "leg joint tracking RMS while walking: actuator control scheme on %.4f rad, off "
        "%.4f rad (ratio %.2f)\n",
        rms_on, rms_off, rms_on / rms_off);
    std::ofstream(runDir() + "/walking_tracking.txt")
        << "rms_on_rad " << rms_on_c << "\nrms_on_whole_walk_rad " << rms_on << "\nrms_off_rad "
        << rms_off << "\ncompute_fraction " << frac << "\ncompute_mean_us " << mean_us << "\n";
    EXPECT_LE(rms_on_c, 0.5 * rms_off);
}

TEST_F(Walking, Backward) {
    walk("walk_backward", {{-0.1, 0, 0}});
    EXPECT_LT(table().back().got.vx, -0.04);
}

TEST_F(Walking, SidewaysLeft) {
    walk("walk_left", {{0, 0.05, 0}});
    EXPECT_GT(table().back().got.vy, 0.02);
}

TEST_F(Walking, SidewaysRight) {
    walk("walk_right", {{0, -0.05, 0}});
    EXPECT_LT(table().back().got.vy, -0.02);
}

TEST_F(Walking, TurnLeft) {
    walk("walk_turn_left", {{0, 0, 0.2}});
    EXPECT_GT(table().back().got.wz, 0.1);
}

TEST_F(Walking, TurnRight) {
    walk("walk_turn_right", {{0, 0, -0.2}});
    EXPECT_LT(table().back().got.wz, -0.1);
}

TEST_F(Walking, OmnidirectionalMix) {
    auto log = walk("walk_omni", {{0.10, 0, 0},
                                  {0.08, 0.04, 0},
                                  {0.05, 0, 0.15},
                                  {-0.06, -0.04, 0},
                                  {0, 0.04, -0.15},
                                  {0.12, 0, -0.1}});
    const double D = std::max(walkDuration(), 3.0 * 6);
    checkComWhileWalking(*log, "walk_omni", kStand, kStand + D + 1.0);

    // The plots of issue 4 from this walking run: gait phase, joint commands vs positions,
    // footprints (and the rest of stride-plot's set).
    drawAndCheckPlots(runDir() + "/" + runName("walk_omni"),
                      {"gait", "leg_joints", "footsteps", "fused_angles", "com_dcm"});
}

// Maximum stable forward speed, open loop (run by hand, skipped in ctest):
//   STRIDE_WALK_PROBE_GRADS=0.15,0.2,0.25 STRIDE_WALK_DURATION_S=20 tools/netns/stride-netns
//     build-gait/bin/integration_test_walking --gtest_filter=Walking.ForwardSpeedProbe
// walks at v_g.x = 1 with each sagittal swing gradient (rad per unit v_g.x) and tabulates the
// achieved speed and whether it fell.
TEST_F(Walking, ForwardSpeedProbe) {
    const char* env = std::getenv("STRIDE_WALK_PROBE_GRADS");
    if (!env) GTEST_SKIP() << "set STRIDE_WALK_PROBE_GRADS";
    std::stringstream ss(env);
    std::string item;
    const std::string base = readFile(sourceDir() + "/config/processes.yaml");
    const std::string key = "sag_swing_grad_fwd_rad: ";
    while (std::getline(ss, item, ',')) {
        std::string s = base;
        const auto at = s.find(key);
        ASSERT_NE(at, std::string::npos);
        s.replace(at, s.find('\n', at) - at, key + item);
        const std::string cfg = runDir() + "/processes-probe-" + item + ".yaml";
        std::ofstream(cfg) << s;
        // 1 m/s saturates v_g.x at the norm limit 1.
        walk("walk_probe_" + item, {{1.0, 0, 0}}, {"CONFIG=" + cfg});
    }
}
