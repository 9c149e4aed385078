// Open-loop omnidirectional walking in the lockstep simulator through the real process group
// (issue 4): forward, backward, sideways both ways, turning both ways and an omnidirectional mix,
// none falling, each following its command (a stated fraction of it, expectFollows), with a
// table of commanded vs achieved velocity (SIM_TRUTH); joint tracking error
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
    return writeConfig("no-feedforward", {{"walking_control.use_feedforward", "false"},
                                          {"walking_control.feedforward_torques", "false"}});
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

// How closely the open-loop gait must follow its command. The command map (config/processes.yaml
// walking_control.command_map) is calibrated so that v_g maps to the velocity the gait achieves:
// a commanded axis must reach the command within +-kAxisTolerance of it (75 % to 125 %; the
// single-axis runs were within 11 % when this was written); an axis commanded zero may drift by
// at most kDriftFraction of the largest translational command (m/s) of the run, or of the map's
// full scale on that axis when the run commands none (and always for the turn rate). The
// omnidirectional mix's segments (2 s windows, each after a change of command in every axis) get
// kMixTolerance on both (three mixes 10 %, issue 19: see OmnidirectionalMix).
constexpr double kAxisTolerance = 0.25, kDriftFraction = 0.3, kMixTolerance = 0.5;
constexpr double kFullScale[3] = {0.20, 0.09, 0.28};  // command_map max_forward / sideways / turn

void expectFollows(const std::string& what, const Segment& cmd, const Achieved& got,
                   double tolerance, double drift_fraction = kDriftFraction) {
    const double c[3] = {cmd.vx, cmd.vy, cmd.wz}, g[3] = {got.vx, got.vy, got.wz};
    const char* axis[3] = {"vx", "vy", "wz"};
    const double translational = std::max(std::abs(cmd.vx), std::abs(cmd.vy));
    for (int k = 0; k < 3; ++k) {
        if (c[k] != 0.0) {
            EXPECT_NEAR(g[k], c[k], tolerance * std::abs(c[k]))
                << what << ": " << axis[k] << " " << g[k] << " for a command of " << c[k];
            continue;
        }
        const double scale =
            k < 2 ? (translational > 0 ? translational : kFullScale[k]) : kFullScale[2];
        EXPECT_LE(std::abs(g[k]), drift_fraction * scale)
            << what << ": " << axis[k] << " drifts " << g[k] << " while commanded 0";
    }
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
                                Achieved* whole_out = nullptr, double min_segment_s = 3.0) {
    // At least min_segment_s per command segment, so that the limited gait command settles.
    const double D = std::max(walkDuration(), min_segment_s * segs.size());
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
    expectFollows("walk_forward", table().back().cmd, table().back().got, kAxisTolerance);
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
    expectFollows("walk_backward", table().back().cmd, table().back().got, kAxisTolerance);
    // Backward walking drifted 0.008 rad/s in yaw (issue 19); the command map cancels it.
    EXPECT_LT(std::abs(table().back().got.wz), 0.002) << "backward yaw drift";
}

TEST_F(Walking, SidewaysLeft) {
    walk("walk_left", {{0, 0.05, 0}});
    expectFollows("walk_left", table().back().cmd, table().back().got, kAxisTolerance);
}

TEST_F(Walking, SidewaysRight) {
    walk("walk_right", {{0, -0.05, 0}});
    expectFollows("walk_right", table().back().cmd, table().back().got, kAxisTolerance);
}

TEST_F(Walking, TurnLeft) {
    walk("walk_turn_left", {{0, 0, 0.2}});
    expectFollows("walk_turn_left", table().back().cmd, table().back().got, kAxisTolerance);
}

TEST_F(Walking, TurnRight) {
    walk("walk_turn_right", {{0, 0, -0.2}});
    expectFollows("walk_turn_right", table().back().cmd, table().back().got, kAxisTolerance);
}

TEST_F(Walking, OmnidirectionalMix) {
    // Six commands, 5 s each; the three forward mixes (forward + left, forward + left turn,
    // forward + right turn) are held for two segments (10 s).
    // tolerance: of each axis (expectFollows), see the finding below.
    struct Mix {
        Segment cmd;
        bool checked;
        double tolerance;
    };
    constexpr double kHeld = 0.1;  // issue 19's target for combined commands
    const std::vector<Mix> mixes = {
        {{0.10, 0, 0}, false, kMixTolerance}, {{0.08, 0.04, 0}, true, kHeld},
        {{0.05, 0, 0.15}, true, kHeld},       {{-0.06, -0.04, 0}, false, kMixTolerance},
        {{0, 0.04, -0.15}, false, kHeld},     {{0.12, 0, -0.1}, true, kMixTolerance}};
    std::vector<Segment> segs;
    for (const Mix& m : mixes)
        for (int k = 0; k < (m.checked ? 2 : 1); ++k) segs.push_back(m.cmd);
    // 5 s per segment: the limited gait command takes up to ~2 s to reach a segment's command
    // (|d v_g| 0.6 at 0.5 /s plus the jerk limit) and the gait's velocity follows it about a
    // gait cycle later (GAIT_STATE.gait_cmd vs SIM_TRUTH of 3 s segments, issue 18: in the last
    // second of a 3 s segment the lateral velocity still had the previous segment's sign).
    constexpr double kSegment_s = 5.0;
    auto log = walk("walk_omni", segs, {}, true, nullptr, kSegment_s);
    const double D = std::max(walkDuration(), kSegment_s * segs.size());
    // Each command's velocity over the end of its segment(s): 2 s (two gait cycles, so the sway
    // cancels), 4 s for the held mixes. Finding (issue 19, Walking.MixProbe): issue 18's
    // "forward-dominated mixes lose the side step (30 %) and the turn (6 %)" were transients
    // that depend on the previous command, not a static loss. With the per-axis map the held
    // mixes walked (0.08, 0.04, 0): 0.081 / 0.039 / 0.018, (0.05, 0, 0.15): 0.054 / 0.009 / 0.179
    // (19 % fast), (0.12, 0, -0.1): 0.127 / -0.003 / -0.117 (17 % fast). The command map's
    // combined terms (command_map.hpp: the turn gain with forward walking, the yaw of a forward
    // side step, the lateral drift of a forward turn) bring the first two within 10 % on every
    // axis: 0.084 / 0.041 / -0.015 and 0.051 / 0.003 / 0.151 (zero axes: drift <= 10 % of the
    // largest translational command, of the full turn scale for wz). (0, 0.04, -0.15), on the
    // per-axis map (v_g.x = 0), walks -0.001 / 0.042 / -0.143 after them, within 10 % too
    // (0.006 / 0.054 / -0.145 after the per-axis map's mixes: the history again, checked as is).
    // (0.12, 0, -0.1) does not settle: held 10 s its yaw rate in 1 s bins ran -0.137 -0.159
    // +0.029 -0.065 -0.067 -0.172 -0.073 -0.099 -0.020 -0.027 rad/s (last 4 s: 0.103 / -0.001 /
    // -0.055), and -0.08 .. -0.14 when the backward segment before it had the combined terms too
    // (-0.114 over 4 s): the open-loop gait's state, not the map (its command is held and limited
    // long before), so it keeps kMixTolerance, as the unheld mixes. Held 30 s from standing it
    // averages -0.1045 rad/s over t = 6..32 s (within 5 %), but its 4 s windows range -0.081 ..
    // -0.122 (1 s bins -0.06 .. -0.13).
    const auto truth = log->decode<stride::sim_truth_t>("SIM_TRUTH");
    const double seg_s = D / segs.size();
    std::printf(
        "walk_omni per command (last 2 s, held mixes last 4 s):\n"
        "  cmd vx   vy     wz   | got vx   vy     wz\n");
    std::size_t end = 0;
    for (std::size_t i = 0; i < mixes.size(); ++i) {
        end += mixes[i].checked ? 2 : 1;
        const double t1 = kStand + seg_s * end;
        const Achieved got = achieved(truth, t1 - (mixes[i].checked ? 4.0 : 2.0), t1);
        const Segment& c = mixes[i].cmd;
        std::printf("  %6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f%s\n", c.vx, c.vy, c.wz, got.vx, got.vy,
                    got.wz, mixes[i].checked ? " (held)" : "");
        const double tol = mixes[i].tolerance;
        expectFollows("walk_omni command " + std::to_string(i + 1), c, got, tol, tol);
    }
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
    while (std::getline(ss, item, ',')) {
        const std::string cfg =
            writeConfig("probe-" + item, {{"walking_control.cpg.sag_swing_grad_fwd_rad", item}});
        // 1 m/s saturates v_g.x at the norm limit 1.
        walk("walk_probe_" + item, {{1.0, 0, 0}}, {"CONFIG=" + cfg});
    }
}

// Combined-command probe for the command map calibration (run by hand, skipped in ctest):
//   STRIDE_WALK_MIX_PROBE='0.12,0,-0.1;0.12,0,-0.2;0.08,0.04,0' tools/netns/stride-netns
//     build/bin/integration_test_walking --gtest_filter=Walking.MixProbe
// walks the segments (5 s each, as OmnidirectionalMix) and prints each one's velocity over its
// last 2 s; STRIDE_WALK_PROBE_CONFIG=path runs another processes.yaml.
TEST_F(Walking, MixProbe) {
    const char* env = std::getenv("STRIDE_WALK_MIX_PROBE");
    if (!env) GTEST_SKIP() << "set STRIDE_WALK_MIX_PROBE";
    std::vector<Segment> segs;
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ';')) {
        Segment g{};
        ASSERT_EQ(std::sscanf(item.c_str(), "%lf,%lf,%lf", &g.vx, &g.vy, &g.wz), 3) << item;
        segs.push_back(g);
    }
    ASSERT_FALSE(segs.empty());
    std::vector<std::string> sets;
    if (const char* cfg = std::getenv("STRIDE_WALK_PROBE_CONFIG"))
        sets.push_back(std::string("CONFIG=") + cfg);
    constexpr double kSegment_s = 5.0;
    auto log = walk("walk_mix_probe", segs, sets, false, nullptr, kSegment_s);
    const double D = std::max(walkDuration(), kSegment_s * segs.size());
    const auto truth = log->decode<stride::sim_truth_t>("SIM_TRUTH");
    std::printf(
        "walk_mix_probe per segment (last 2 s):\n  cmd vx   vy     wz   | got vx   vy     wz\n");
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const double t1 = kStand + D / segs.size() * (i + 1);
        const Achieved got = achieved(truth, t1 - 2.0, t1);
        std::printf("  %6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f%s\n", segs[i].vx, segs[i].vy,
                    segs[i].wz, got.vx, got.vy, got.wz, got.fell ? " FELL" : "");
    }
}
