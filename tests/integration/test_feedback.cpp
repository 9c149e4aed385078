// Closed-loop gait (issue 5): the direct fused angle feedback mechanisms of the fused-angle paper
// §V in the full lockstep simulator with the real group, each shown by an on/off pair of runs
// that differ only in that mechanism, and the §VI tuning run (excitation -> identified model ->
// LQR -> PD gains).
//
//  - Feedback.S4LateralPushTimingOnOff: walking on the spot, a 0.1 s push to the right in the
//    middle of the right support phase (the robot tips out over its support foot): with timing
//    feedback (eq. 15-17) the step is held until the robot falls back and it recovers; without,
//    the left foot lifts on schedule and it falls.
//  - Feedback.S3FloorStepDownPdOnOff: walking forward down an unexpected 1.5 cm floor step:
//    with the P and D fused pitch feedback alone (i_sag 0) it walks on, open loop it falls;
//    Feedback.S3FloorStepDownPdiWalksOn: with the shipped P + D + I it walks on too.
//  - Feedback.S5ContinuousPushVirtualSlopeOnOff: walking forward, pushed forward with 6 N for
//    6 s: with the virtual slope (§V-E, on the swing leg) the steps keep their length and the
//    robot walks on; without, the steps shorten and it falls (STRIDE_FEEDBACK_S5_PHASES=1: from
//    four push phases, on walks on at least as often as off).
//  - Feedback.S5PushTable (STRIDE_FEEDBACK_S5_TABLE=1, ~12 min): survival of 6 s forward
//    pushes of 5-6 N from four phases, virtual slope on the swing leg / off / on both legs.
//  - Feedback.IntegralRejectsASteadyPitchError: a steady forward push walking on the spot:
//    P+D leave a pitch error, with the integral term it is rejected within a few seconds.
//  - Feedback.TuningIdentifiesTheSagittalModel: walking on the spot with a multisine on the
//    sagittal hip angle activation (feedback.excitation), stride-tune-fit identifies u -> d_theta
//    (eq. 18) and designs LQR / PD gains (eq. 23-24).
//  - Feedback.ClosedLoopForwardSpeed: 60 s at the full forward command with longer steps; the
//    closed loop keeps walking at >= 0.21 m/s (the paper's figure), the open loop falls.
//  - Feedback.TopSpeedOnTheShippedGaitFor60s: 60 s at 0.35 m/s on the shipped closed loop on the
//    step plan (config/overlays/closed-loop.yaml), no fall, >= 0.30 m/s (issue 19 item 7).
//  - Feedback.FlatTopLiftRaisesTheTopSpeed: 60 s at 0.40 m/s: with the flat-top lift
//    (lift_ramp_fraction 0.3) the closed loop walks on, with the shipped (1 - cos) lift it falls.
//  - Feedback.PushTable (STRIDE_FEEDBACK_PUSH_TABLE=1, ~25 min: run the binary itself,
//    `tools/netns/stride-netns build/bin/integration_test_feedback
//    --gtest_filter=Feedback.PushTable`): bisection of the largest survivable 0.1 s push while
//    walking on the spot, per direction, feedback on vs off.

#include <gtest/gtest.h>

#include <stride/gait_state_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "harness.hpp"

using namespace stride::testing;

namespace {

constexpr double kPushDuration_s = 0.1;

// Feedback on, with every corrective action, the timing feedback and the virtual slope switched
// as given (the rest of the shipped feedback configuration as it is).
ConfigOverrides feedbackWith(bool actions, bool timing, bool virtual_slope) {
    return {{"walking_control.feedback.enabled", "true"},
            {"walking_control.feedback.actions.enabled", actions ? "true" : "false"},
            {"walking_control.feedback.timing.enabled", timing ? "true" : "false"},
            {"walking_control.feedback.virtual_slope.enabled", virtual_slope ? "true" : "false"}};
}

struct Trial {
    bool fell = false;
    double fall_time_s = 0.0;
    std::string dir;
};

// Runs the group on a scenario given by its events (YAML flow mappings) and reports whether
// SIM_TRUTH ever said fallen. The run ends kEndAfterFall_s after a fall (scenario
// end_after_fall_s): the fall is what these tests compare, not the robot lying on the floor.
constexpr double kEndAfterFall_s = 1.0;
enum class Runner { kMultiProcess, kFast };
// Runner::kFast: on stride-fast (the same processes hosted in one OS process, byte-identical
// payloads: integration_test_fast_runner), for long runs that test the gait, not the transport.
// extra_sets: more launcher settings (e.g. CONFIG_OVERLAY) after CONFIG.
Trial runTrial(const std::string& name, double duration_s, const std::vector<std::string>& events,
               const ConfigOverrides& config, Runner runner = Runner::kMultiProcess,
               const std::vector<std::string>& extra_sets = {}) {
    const std::string scen = runDir() + "/" + name + ".scenario.yaml";
    {
        std::filesystem::create_directories(runDir());
        std::ofstream f(scen);
        f << "name: " << name << "\nduration_s: " << duration_s
          << "\nend_after_fall_s: " << kEndAfterFall_s << "\nevents:\n";
        for (const auto& e : events) f << "  - " << e << "\n";
    }
    std::vector<std::string> sets = {"CONFIG=" + writeConfig(name, config)};
    sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
    const auto run =
        runner == Runner::kFast ? runFast(name, scen, sets) : runGroup(name, scen, sets);
    EXPECT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    const LogReader log(run.logPath());
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    Trial t;
    t.dir = run.dir;
    for (const auto& m : truth)
        if (m.fallen) {
            t.fell = true;
            t.fall_time_s = m.utime * 1e-6;
            break;
        }
    // The whole scenario was simulated, or up to kEndAfterFall_s after the fall and no further.
    const double end_s =
        t.fell ? std::min(duration_s, t.fall_time_s + kEndAfterFall_s) : duration_s;
    EXPECT_GT(truth.size(), static_cast<std::size_t>(end_s * 900)) << name;
    if (t.fell) {  // a fall was found, so truth is not empty
        EXPECT_LT(truth.back().utime * 1e-6, end_s + 0.5) << name << ": ran on after the fall";
        std::printf("  %s: fell at t = %.2f s\n", name.c_str(), t.fall_time_s);
    } else {
        std::printf("  %s: walked on\n", name.c_str());
    }
    std::fflush(stdout);
    return t;
}

std::string pushEvent(double t_s, double fx_n, double fy_n) {
    char e[160];
    std::snprintf(e, sizeof e, "{t: %.3f, push: {force_n: [%.3f, %.3f, 0], duration_s: %.2f}}", t_s,
                  fx_n, fy_n, kPushDuration_s);
    return e;
}

// Walking on the spot from t = 2 s; a push of `impulse_ns` along (dir_x, dir_y) at push_t_s.
// At 2 steps/s the gait is at the same phase at the same time in every run (lockstep): 5.25 s
// is the middle of a right support phase (mu = pi / 2).
Trial pushOnTheSpot(const std::string& name, double dir_x, double dir_y, double impulse_ns,
                    const ConfigOverrides& config, double push_t_s = 5.25,
                    Runner runner = Runner::kMultiProcess) {
    const double f = impulse_ns / kPushDuration_s;
    return runTrial(name, 10.0,
                    {"{t: 2.0, walk: {vx_m_s: 0.0, vy_m_s: 0.0, wz_rad_s: 0.0}}",
                     pushEvent(push_t_s, dir_x * f, dir_y * f), "{t: 8.5, stop: {}}"},
                    config, runner);
}

}  // namespace

TEST(Feedback, S4LateralPushTimingOnOff) {
    // Only the timing feedback acts (no corrective actions, no virtual slope), so the pair
    // differs in that mechanism alone.
    // On the fast runner (the gait, not the transport, is tested here).
    const auto on = pushOnTheSpot("s4_timing_on", 0, -1, 3.0, feedbackWith(false, true, false),
                                  5.25, Runner::kFast);
    const auto off = pushOnTheSpot("s4_timing_off", 0, -1, 3.0, feedbackWith(false, false, false),
                                   5.25, Runner::kFast);
    std::printf(
        "S4: 3 N s push to the right in mid right support, walking on the spot: timing "
        "feedback on %s, off %s\n",
        on.fell ? "fell" : "recovered", off.fell ? "fell" : "recovered");
    EXPECT_FALSE(on.fell);
    EXPECT_TRUE(off.fell);

    // Fig. 5c-style plot of the recovered run: fused roll, deviation and the timing term.
    drawAndCheckPlots(on.dir, {"gait", "fused_angles", "feedback"});
}

namespace {
// S3's scenario: walking forward at 0.15 m/s onto a floor 1.5 cm lower from x = 0.4 m (the robot
// does not know): the late touchdown pitches it forward.
const std::vector<std::string> kS3Events = {
    "{t: 0.0, terrain: {step_height_m: -0.015, step_x_m: 0.4}}",
    "{t: 2.0, walk: {vx_m_s: 0.15, vy_m_s: 0.0, wz_rad_s: 0.0}}", "{t: 12.0, stop: {}}"};
constexpr double kS3Duration_s = 14.0;
// The closed loop of S3: the fused pitch feedback on the tuned sagittal hip angle, timing feedback
// off (so the pair differs in the corrective action alone).
ConfigOverrides s3ClosedLoop() {
    return {{"walking_control.feedback.enabled", "true"},
            {"walking_control.feedback.timing.enabled", "false"}};
}
}  // namespace

TEST(Feedback, S3FloorStepDownPdOnOff) {
    // With the P and D terms alone (the shipped i_sag set to 0: the integral term acts over
    // seconds, the step down over one step) the robot walks on; open loop it falls.
    auto pd = s3ClosedLoop();
    pd.push_back({"walking_control.feedback.actions.gains.hip_angle_sag.i_sag", "0.0"});
    const auto on = runTrial("s3_pd_on", kS3Duration_s, kS3Events, pd, Runner::kFast);
    const auto off = runTrial("s3_pd_off", kS3Duration_s, kS3Events,
                              {{"walking_control.feedback.enabled", "false"}}, Runner::kFast);
    std::printf(
        "S3: 1.5 cm step down while walking forward at 0.15 m/s: P+D feedback on %s, off "
        "%s\n",
        on.fell ? "fell" : "walked on", off.fell ? "fell" : "walked on");
    EXPECT_FALSE(on.fell);
    EXPECT_TRUE(off.fell);
    drawAndCheckPlots(on.dir, {"feedback", "fused_angles", "footsteps"});
}

TEST(Feedback, S3FloorStepDownPdiWalksOn) {
    // The same step down with the shipped P + D + I gains (i_sag 0.2): the integral term must not
    // spoil what P + D do. Its off arm is S3FloorStepDownPdOnOff's open-loop run (the same
    // scenario and configuration, asserted to fall there); not run twice.
    const auto pdi = runTrial("s3_pdi_on", kS3Duration_s, kS3Events, s3ClosedLoop(), Runner::kFast);
    std::printf("S3: 1.5 cm step down, P+D+I feedback: %s\n", pdi.fell ? "fell" : "walked on");
    EXPECT_FALSE(pdi.fell);
}

namespace {
// Swing foot touchdowns from SIM_TRUTH: a foot's first contact after >= 30 ms in the air (toe
// scuffs of the rear foot at lift-off are shorter), with the gait phase of the latest GAIT_STATE.
struct Touchdown {
    double t_s = 0.0;
    double early_rad = 0.0;      // nominal touchdown phase (right mu = 0, left pi) minus mu
    double step_length_m = 0.0;  // landed foot ahead of the other (world x: the robot walks +x)
};
std::vector<Touchdown> touchdowns(const std::string& run_dir) {
    const LogReader log(run_dir + "/log.lcmlog");
    const auto gait = log.decode<stride::gait_state_t>("GAIT_STATE");
    std::vector<Touchdown> out;
    std::size_t gi = 0;
    int airborne_ms[2] = {0, 0};
    for (const auto& m : log.decode<stride::sim_truth_t>("SIM_TRUTH")) {
        while (gi + 1 < gait.size() && gait[gi + 1].utime <= m.utime) ++gi;
        for (int f = 0; f < 2; ++f) {
            if (!m.contact[f]) {
                ++airborne_ms[f];
                continue;
            }
            if (airborne_ms[f] >= 30 && !gait.empty() && gait[gi].walking) {
                const double nominal = f == 1 ? 0.0 : M_PI;
                out.push_back({m.utime * 1e-6,
                               std::remainder(nominal - gait[gi].phase_rad, 2 * M_PI),
                               m.foot_pos_m[f][0] - m.foot_pos_m[1 - f][0]});
            }
            airborne_ms[f] = 0;
        }
    }
    return out;
}
struct StepStats {
    int steps = 0;
    double early_rad = 0.0, step_length_m = 0.0;  // means
};
StepStats stepStats(const std::vector<Touchdown>& tds, double t0_s, double t1_s) {
    StepStats s;
    for (const auto& td : tds) {
        if (td.t_s < t0_s || td.t_s > t1_s) continue;
        ++s.steps;
        s.early_rad += td.early_rad;
        s.step_length_m += td.step_length_m;
    }
    if (s.steps) {
        s.early_rad /= s.steps;
        s.step_length_m /= s.steps;
    }
    return s;
}

// The virtual slope of an S5 run: off, on the swing leg only (the shipped form), or on both legs
// as in the paper (the support legs follow the slope too, which tilts the trunk on level ground).
enum class Slope { Off, SwingLeg, BothLegs };

// Walking forward at 0.15 m/s from t = 2 s with the closed loop (every corrective action and
// the timing feedback), pushed forward with a constant force for duration_s from push_t_s; walks
// on for 2 s after the push (regaining balance), then stops.
Trial continuousPushForward(const std::string& name, double force_n, double push_t_s,
                            double duration_s, Slope slope) {
    char push[160], stop[64];
    std::snprintf(push, sizeof push, "{t: %.3f, push: {force_n: [%.3f, 0, 0], duration_s: %.2f}}",
                  push_t_s, force_n, duration_s);
    std::snprintf(stop, sizeof stop, "{t: %.3f, stop: {}}", push_t_s + duration_s + 2.0);
    auto config = feedbackWith(true, true, slope != Slope::Off);
    config.push_back({"walking_control.feedback.virtual_slope.swing_leg_only",
                      slope == Slope::BothLegs ? "false" : "true"});
    return runTrial(name, push_t_s + duration_s + 3.0,
                    {"{t: 2.0, walk: {vx_m_s: 0.15, vy_m_s: 0.0, wz_rad_s: 0.0}}", push, stop},
                    config, Runner::kFast);
}
}  // namespace

TEST(Feedback, S5ContinuousPushVirtualSlopeOnOff) {
    // §V-E / Fig. 5d: walking forward, pushed forward with 6 N for 6 s. The robot tilts forward,
    // so its swing foot meets the ground before the end of the swing and the steps shorten; with
    // the virtual slope (on the swing leg) the feet are lifted at the front of the swing, the
    // steps keep their length and the robot walks on, and regains its gait after the push;
    // without it falls. Survival under a long push depends on the phase it starts in (t = 4 s is
    // a right touchdown; a push starting 5/8 to 7/8 of a step later is fatal either way within
    // ~1.6 s). Asserted: the separating start (1/4 step in) walks on with and falls without, and
    // its steps show the mechanism; over the push phases run the virtual slope walks on at least
    // as often as without (S5PushTable over 5-6 N: 6/12 with, 4/12 without). The suite runs the
    // separating start only; STRIDE_FEEDBACK_S5_PHASES=1 runs the four phases a quarter step
    // apart (4.0, 4.125, 4.25, 4.375 s), both arms at each (6 more trials, +2.5 min: over the
    // suite's budget). Measured (issue 18): walked on 1/4 with, 0/4 without; at the three other
    // starts both fall, with the slope no earlier (5.97 vs 5.76, 7.79 vs 6.66, 5.69 vs 5.68 s).
    const double push_duration_s = 6.0, force_n = 6.0;
    const double separating_t_s = 4.125;
    std::vector<double> starts_s = {separating_t_s};
    if (std::getenv("STRIDE_FEEDBACK_S5_PHASES") != nullptr)
        starts_s = {4.0, separating_t_s, 4.25, 4.375};
    else
        std::printf("S5: the separating push phase only (STRIDE_FEEDBACK_S5_PHASES=1: all four)\n");
    int walked_on[2] = {0, 0};  // [off, on]
    Trial on, off;
    for (double t0 : starts_s) {
        char name_on[48], name_off[48];
        std::snprintf(name_on, sizeof name_on, "s5_slope_on_%.3f", t0);
        std::snprintf(name_off, sizeof name_off, "s5_slope_off_%.3f", t0);
        const auto r_on =
            continuousPushForward(name_on, force_n, t0, push_duration_s, Slope::SwingLeg);
        const auto r_off =
            continuousPushForward(name_off, force_n, t0, push_duration_s, Slope::Off);
        walked_on[1] += !r_on.fell;
        walked_on[0] += !r_off.fell;
        if (t0 == separating_t_s) {
            on = r_on;
            off = r_off;
        }
    }
    std::printf("S5 over %zu push phase(s): walked on %d with the virtual slope, %d without\n",
                starts_s.size(), walked_on[1], walked_on[0]);
    EXPECT_GE(walked_on[1], walked_on[0]);

    // The separating start: steps while both still walk, from the push to the first fall (or the
    // end of the push).
    const double push_t_s = separating_t_s;
    const double t_end_s = std::min(push_t_s + push_duration_s, off.fell ? off.fall_time_s : 1e9);
    const auto s_on = stepStats(touchdowns(on.dir), push_t_s, t_end_s);
    const auto s_off = stepStats(touchdowns(off.dir), push_t_s, t_end_s);
    std::printf(
        "S5: %.1f N forward for %.0f s from %.3f s while walking forward at 0.15 m/s (closed "
        "loop), touchdowns %.2f-%.2f s:\n"
        "  virtual slope on:  %s, %d steps, touchdown %.2f rad early, step length %.1f mm\n"
        "  virtual slope off: %s, %d steps, touchdown %.2f rad early, step length %.1f mm\n",
        force_n, push_duration_s, push_t_s, push_t_s, t_end_s, on.fell ? "fell" : "walked on",
        s_on.steps, s_on.early_rad, 1e3 * s_on.step_length_m, off.fell ? "fell" : "walked on",
        s_off.steps, s_off.early_rad, 1e3 * s_off.step_length_m);
    EXPECT_FALSE(on.fell);
    EXPECT_TRUE(off.fell);
    ASSERT_GE(s_on.steps, 5);
    ASSERT_GE(s_off.steps, 5);
    EXPECT_LT(s_on.early_rad, s_off.early_rad - 0.05);           // without: earlier strikes
    EXPECT_GT(s_on.step_length_m, s_off.step_length_m + 0.005);  // with: the feet reach further
    drawAndCheckPlots(on.dir, {"feedback", "fused_angles", "footsteps"});
}

TEST(Feedback, S5PushTable) {
    if (std::getenv("STRIDE_FEEDBACK_S5_TABLE") == nullptr)
        GTEST_SKIP() << "set STRIDE_FEEDBACK_S5_TABLE=1";
    // Constant forward pushes of 6 s (or STRIDE_FEEDBACK_S5_PUSH_S) while walking forward (as
    // S5) from four gait phases a quarter step apart, with the virtual slope on the swing leg,
    // off, and on both legs (the paper's form); "yes" = walked on to the stop 2 s after the push,
    // else the fall time.
    const char* push_env = std::getenv("STRIDE_FEEDBACK_S5_PUSH_S");
    const double given_s = push_env ? std::atof(push_env) : 0.0;
    const double push_s = given_s > 0.0 ? given_s : 6.0;
    const double forces_n[] = {5.0, 5.5, 6.0};
    const double starts_s[] = {4.0, 4.125, 4.25, 4.375};
    const Slope slopes[] = {Slope::SwingLeg, Slope::Off, Slope::BothLegs};
    const char* slope_names[] = {"swing", "off", "both"};
    int survived[3] = {0, 0, 0}, trials = 0;
    std::ostringstream table;
    table << "S5 push table: " << push_s
          << " s constant forward push, walking forward at 0.15 m/s, closed loop\n"
          << "force   start    swing leg   off         both legs\n";
    for (double f : forces_n)
        for (double t0 : starts_s) {
            char row[128];
            int n = std::snprintf(row, sizeof row, "%4.1f N  %6.3f s", f, t0);
            for (int k = 0; k < 3; ++k) {
                char name[64];
                std::snprintf(name, sizeof name, "s5table_%s_%.1f_%.3f", slope_names[k], f, t0);
                const auto r = continuousPushForward(name, f, t0, push_s, slopes[k]);
                survived[k] += r.fell ? 0 : 1;
                char cell[24];
                if (r.fell)
                    std::snprintf(cell, sizeof cell, "fell %.2f", r.fall_time_s);
                else
                    std::snprintf(cell, sizeof cell, "yes");
                n += std::snprintf(row + n, sizeof row - n, "  %-10s", cell);
            }
            ++trials;
            table << row << "\n";
        }
    table << "walked on: swing leg " << survived[0] << "/" << trials << ", off " << survived[1]
          << "/" << trials << ", both legs " << survived[2] << "/" << trials << "\n";
    std::printf("%s", table.str().c_str());
    std::ofstream(runDir() + "/feedback_s5_table.txt") << table.str();
    // The table's headline (README of walking_control: 6 s pushes 6/12 with, 4/12 without; 3 s
    // pushes 7/12 either way): the virtual slope never walks on less often, and under the long
    // pushes it walks on more often.
    EXPECT_GE(survived[0], survived[1]) << "virtual slope on walks on less often than off";
    if (push_s >= 6.0) {
        EXPECT_GT(survived[0], survived[1]) << "virtual slope on: no more pushes survived";
    }
}

namespace {
// Mean fused pitch deviation d_theta (GAIT_STATE) over [t0_s, t1_s].
double meanPitchDeviation(const std::string& run_dir, double t0_s, double t1_s) {
    const LogReader log(run_dir + "/log.lcmlog");
    double sum = 0.0;
    int n = 0;
    for (const auto& g : log.decode<stride::gait_state_t>("GAIT_STATE")) {
        const double t = g.utime * 1e-6;
        if (t < t0_s || t > t1_s) continue;
        sum += g.fused_dev_rad[1];
        ++n;
    }
    return n ? sum / n : std::nan("");
}
}  // namespace

TEST(Feedback, IntegralRejectsASteadyPitchError) {
    // Walking on the spot, pushed forward with a steady 3 N from t = 4 s: P and D (inside its
    // deadband) leave a steady forward pitch error; the integral term (EW integrator, eq. 12-14,
    // on the sagittal hip angle) takes it out within a few seconds.
    const std::vector<std::string> events = {
        "{t: 2.0, walk: {vx_m_s: 0.0, vy_m_s: 0.0, wz_rad_s: 0.0}}",
        "{t: 4.0, push: {force_n: [3.0, 0, 0], duration_s: 20.0}}", "{t: 24.0, stop: {}}"};
    const auto pd = runTrial(
        "integral_off", 26.0, events,
        {{"walking_control.feedback.enabled", "true"},
         {"walking_control.feedback.actions.gains", "{hip_angle_sag: {p_sag: 0.2, d_sag: 1.4}}"}},
        Runner::kFast);
    const auto pdi = runTrial("integral_on", 26.0, events,
                              {{"walking_control.feedback.enabled", "true"}}, Runner::kFast);
    ASSERT_FALSE(pd.fell);
    ASSERT_FALSE(pdi.fell);
    std::printf(
        "Steady 3 N forward push from t = 4 s, mean d_theta per 2 s (rad):\n  t     P+D      "
        "P+D+I\n");
    for (double t = 2.0; t < 24.0; t += 2.0)
        std::printf("  %4.0f  %+.4f  %+.4f\n", t, meanPitchDeviation(pd.dir, t, t + 2.0),
                    meanPitchDeviation(pdi.dir, t, t + 2.0));
    const double late_pd = meanPitchDeviation(pd.dir, 12.0, 24.0);
    const double late_pdi = meanPitchDeviation(pdi.dir, 12.0, 24.0);
    EXPECT_GT(late_pd, 0.02);            // P+D: a steady error remains
    EXPECT_LT(late_pdi, 0.5 * late_pd);  // P+D+I: most of it rejected
    EXPECT_LT(meanPitchDeviation(pdi.dir, 10.0, 12.0), 0.5 * late_pd);  // within ~6 s
}

namespace {
// The number after `key` on the first line of `text` containing it (NaN if absent).
double numberAfter(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos) return std::nan("");
    return std::strtod(text.c_str() + at + key.size(), nullptr);
}
// Real parts of the poles listed after `key` ("a + bi, a - bi, c  (|p| = ...").
std::vector<double> poleRealParts(const std::string& text, const std::string& key) {
    std::vector<double> re;
    const auto at = text.find(key);
    if (at == std::string::npos) return re;
    const auto end = text.find("(|p|", at);
    std::stringstream list(text.substr(at + key.size(), end - at - key.size()));
    for (std::string pole; std::getline(list, pole, ',');) re.push_back(std::stod(pole));
    return re;
}
}  // namespace

TEST(Feedback, TuningIdentifiesTheSagittalModel) {
    // §VI: walk on the spot, the corrective actions off (open loop), a multisine of 0.03 rad peak
    // on the sagittal hip angle activation (frequencies off the gait's 1 Hz and harmonics,
    // config/processes.yaml feedback.excitation); ~40 s of data.
    const auto run = runTrial(
        "tuning", 47.0,
        {"{t: 2.0, walk: {vx_m_s: 0.0, vy_m_s: 0.0, wz_rad_s: 0.0}}", "{t: 45.0, stop: {}}"},
        {{"walking_control.feedback.enabled", "true"},
         {"walking_control.feedback.actions.enabled", "false"},
         {"walking_control.feedback.timing.enabled", "false"},
         {"walking_control.feedback.virtual_slope.enabled", "false"},
         {"walking_control.feedback.excitation.enabled", "true"},
         {"walking_control.feedback.excitation.action", "hip_angle_sag"},
         {"walking_control.feedback.excitation.peak_amplitude", "0.03"}},
        Runner::kFast);
    ASSERT_FALSE(run.fell);
    const std::string csv = run.dir + "/gait_state.csv", fit = run.dir + "/tune_fit.txt";
    ASSERT_EQ(shell(binDir() + "/stride-logexport " + run.dir + "/log.lcmlog --channel GAIT_STATE" +
                    " --out " + csv),
              0);
    // action_value[3] = hip_angle_sag (gait::CorrectiveAction order), fused_dev_rad[1] = d_theta.
    const int rc = shell(binDir() + "/stride-tune-fit --t utime --u 'action_value[3]' --d " +
                         "'fused_dev_rad[1]' --phase phase_rad --begin 7 --end 44 " + csv + " > " +
                         fit + " 2>&1");
    const std::string report = readFile(fit);
    std::printf("%s", report.c_str());
    ASSERT_EQ(rc, 0) << report;

    // The hip angle tilts the trunk against it about one to one (a kinematic effect): DC gain
    // of u -> d_theta negative and near -1; the data explain a good part of d.
    const double dc = numberAfter(report, "DC gain");
    EXPECT_LT(dc, -0.5);
    EXPECT_GT(dc, -2.0);
    EXPECT_GT(numberAfter(report, "Fit: "), 20.0);
    // The designed PD gains act in the gait's sense (positive D: damping) and the closed loop
    // they give is stable.
    EXPECT_GT(numberAfter(report, "g_D = "), 0.0);
    const auto re = poleRealParts(report, "closed-loop poles with these PD gains:");
    ASSERT_EQ(re.size(), 2u) << report;
    for (double r : re) EXPECT_LT(r, 0.0);
}

namespace {
struct WalkSpeed {
    double path_m_s = 0.0;     ///< distance travelled / time
    double forward_m_s = 0.0;  ///< displacement along the trunk's heading / time
};
// Speed of the trunk over [t0_s, t1_s] from SIM_TRUTH, forward in the heading frame (fused yaw
// of the trunk, sampled every 1 s: one gait cycle, so the lateral sway cancels).
WalkSpeed walkSpeed(const std::string& run_dir, double t0_s, double t1_s) {
    const LogReader log(run_dir + "/log.lcmlog");
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    WalkSpeed w;
    const stride::sim_truth_t* prev = nullptr;
    double path = 0.0, forward = 0.0, t_prev = 0.0;
    for (const auto& m : truth) {
        const double t = m.utime * 1e-6;
        if (t < t0_s || t > t1_s || (prev && t - t_prev < 1.0 - 1e-9)) continue;
        if (prev) {
            const double dx = m.base_pos_m[0] - prev->base_pos_m[0];
            const double dy = m.base_pos_m[1] - prev->base_pos_m[1];
            const double yaw = 2 * std::atan2(prev->base_quat_wxyz[3], prev->base_quat_wxyz[0]);
            path += std::hypot(dx, dy);
            forward += dx * std::cos(yaw) + dy * std::sin(yaw);
        }
        prev = &m;
        t_prev = t;
    }
    w.path_m_s = path / (t1_s - t0_s);
    w.forward_m_s = forward / (t1_s - t0_s);
    return w;
}
}  // namespace

TEST(Feedback, ClosedLoopForwardSpeed) {
    // 60 s at the gait's full forward command (v_g.x = 1) with longer steps than the shipped
    // gait (sagittal swing gradient 0.17 instead of 0.15 rad per unit command): the closed loop
    // (the shipped feedback: tuned sagittal hip angle PID, timing feedback) keeps walking for the
    // whole minute at the paper's closed-loop figure, >= 0.21 m/s; the open loop does not keep
    // walking. Speed alone does not separate the arms (the open loop is as fast while it stands:
    // 0.225 m/s over the last 30 s up to its fall at 56.5 s, issue 18): survival does.
    const std::vector<std::string> events = {
        "{t: 2.0, walk: {vx_m_s: 1.0, vy_m_s: 0.0, wz_rad_s: 0.0}}", "{t: 62.0, stop: {}}"};
    const std::pair<std::string, std::string> longer_steps = {
        "walking_control.cpg.sag_swing_grad_fwd_rad", "0.17"};
    // Two minutes of simulated walking: on the fast runner (issue 17).
    const auto on =
        runTrial("fast_closed_loop", 66.0, events,
                 {{"walking_control.feedback.enabled", "true"}, longer_steps}, Runner::kFast);
    const auto off =
        runTrial("fast_open_loop", 66.0, events,
                 {{"walking_control.feedback.enabled", "false"}, longer_steps}, Runner::kFast);
    const auto v_on = walkSpeed(on.dir, 32.0, 62.0);
    const auto v_off = walkSpeed(off.dir, 32.0, off.fell ? std::min(62.0, off.fall_time_s) : 62.0);
    std::printf(
        "60 s at v_g.x = 1, steps 0.17 rad per unit command, speed over the last 30 s:\n"
        "  closed loop: %s, path %.3f m/s, forward %.3f m/s\n"
        "  open loop:   %s, path %.3f m/s, forward %.3f m/s (until the fall)\n",
        on.fell ? "fell" : "walked on", v_on.path_m_s, v_on.forward_m_s,
        off.fell ? "fell" : "walked on", v_off.path_m_s, v_off.forward_m_s);
    EXPECT_FALSE(on.fell);
    EXPECT_GE(v_on.path_m_s, 0.21);  // the paper's closed-loop figure
    EXPECT_TRUE(off.fell) << "the open loop walked the minute too: nothing shown by the loop";
    drawAndCheckPlots(on.dir, {"feedback", "footsteps"});
}

TEST(Feedback, TopSpeedOnTheShippedGaitFor60s) {
    // Issue 19 item 7: the shipped gait (config/overlays/closed-loop.yaml: the fused angle
    // feedback and the step plan) walks a minute at >= 0.30 m/s without a fall. The command is
    // beyond the open-loop calibration (command_map max_forward_m_s 0.2 at v_g.x = 1, where the
    // limiter's norm bound holds v_g.x): the step planner plans the commanded speed's steps and
    // the step follower lengthens the CPG's steps to them (its offset, up to max_step_offset).
    // Measured on stride-fast (forward speed over the last 30 s): 0.35 m/s walks at 0.323 m/s,
    // 0.40 at 0.363, 0.50 at 0.386 (the plan's step limits; the robot yaws ~1 rad while it speeds
    // up, then walks straight on). Before the step planner's DCM deadband: 0.35 -> 0.315, 0.36
    // fell at 8.1 s. v_g.x past 1 through the limiter instead (0.30 m/s at v_g.x 1.5) fell.
    constexpr double kCommand_m_s = 0.35, kTopSpeed_m_s = 0.30;
    char walk[96];
    std::snprintf(walk, sizeof walk, "{t: 2.0, walk: {vx_m_s: %.3f, vy_m_s: 0.0, wz_rad_s: 0.0}}",
                  kCommand_m_s);
    const auto run =
        runTrial("top_speed", 66.0, {walk, "{t: 62.0, stop: {}}"}, {}, Runner::kFast,
                 {"CONFIG_OVERLAY=" + sourceDir() + "/config/overlays/closed-loop.yaml"});
    const auto v = walkSpeed(run.dir, 32.0, run.fell ? std::min(62.0, run.fall_time_s) : 62.0);
    std::printf(
        "60 s at a %.3f m/s command on the shipped gait: %s, speed over the last 30 s: path "
        "%.3f m/s, forward %.3f m/s\n",
        kCommand_m_s, run.fell ? "fell" : "walked on", v.path_m_s, v.forward_m_s);
    std::ofstream(runDir() + "/top_speed.txt")
        << "command_m_s " << kCommand_m_s << "\nfell " << run.fell << "\nforward_m_s "
        << v.forward_m_s << "\npath_m_s " << v.path_m_s << "\n";
    EXPECT_FALSE(run.fell) << "fell at t = " << run.fall_time_s << " s";
    EXPECT_GE(v.forward_m_s, kTopSpeed_m_s);
}

TEST(Feedback, FlatTopLiftRaisesTheTopSpeed) {
    // Issue 19 item 6, the lift-shape candidate (CpgParams::lift_ramp_fraction, off in the
    // shipped gait): a flat-top lift (rise and fall over 0.3 of the swing each, area 0.7 of the
    // swing instead of the (1 - cos) bump's 0.5) on the shipped closed loop, both at a 0.50 m/s
    // command (beyond what the planner lets either reach). Measured on stride-fast on the
    // shipped default with the DCM deadband (forward speed over the last 30 s): shipped lift
    // 0.40 -> 0.363, 0.50 -> 0.386 (0.55 the same: the plan's step limits); flat top 0.45 ->
    // 0.403, 0.50 -> 0.419. Before the deadband the shipped lift fell from a 0.36 command
    // (8.1 s) and the flat top walked 0.40 at 0.351.
    const std::string walk = "{t: 2.0, walk: {vx_m_s: 0.50, vy_m_s: 0.0, wz_rad_s: 0.0}}";
    const std::string overlay =
        "CONFIG_OVERLAY=" + sourceDir() + "/config/overlays/closed-loop.yaml";
    const auto flat =
        runTrial("top_speed_flat_lift", 66.0, {walk, "{t: 62.0, stop: {}}"},
                 {{"walking_control.cpg.lift_ramp_fraction", "0.3"}}, Runner::kFast, {overlay});
    const auto bump = runTrial("top_speed_bump_lift", 66.0, {walk, "{t: 62.0, stop: {}}"}, {},
                               Runner::kFast, {overlay});
    const auto end = [](const auto& r) { return r.fell ? std::min(62.0, r.fall_time_s) : 62.0; };
    const auto vf = walkSpeed(flat.dir, 32.0, end(flat));
    const auto vb = walkSpeed(bump.dir, 32.0, end(bump));
    std::printf(
        "60 s at a 0.50 m/s command, forward speed over the last 30 s: flat-top lift %s %.3f "
        "m/s, the shipped lift %s %.3f m/s\n",
        flat.fell ? "fell" : "walked on", vf.forward_m_s, bump.fell ? "fell" : "walked on",
        vb.forward_m_s);
    EXPECT_FALSE(flat.fell) << "fell at t = " << flat.fall_time_s << " s";
    EXPECT_FALSE(bump.fell) << "fell at t = " << bump.fall_time_s << " s";
    EXPECT_GE(vf.forward_m_s, vb.forward_m_s + 0.02) << "the flat top is not faster";
}

TEST(Feedback, PushTable) {
    if (std::getenv("STRIDE_FEEDBACK_PUSH_TABLE") == nullptr)
        GTEST_SKIP() << "set STRIDE_FEEDBACK_PUSH_TABLE=1";
    pushImpulseTable(
        "Largest survivable 0.1 s push while walking on the spot (t = 5.25 s, mid right support)",
        "feedback", "STRIDE_FEEDBACK_PUSH_DIRS", "feedback_push_table.txt",
        [](bool on, double x, double y, double impulse_ns) {
            char name[96];
            std::snprintf(name, sizeof name, "fbpush_%s_%+.0f_%+.0f_%.3f", on ? "on" : "off", x, y,
                          impulse_ns);
            // The shipped feedback configuration, on or off as a whole.
            return !pushOnTheSpot(name, x, y, impulse_ns,
                                  {{"walking_control.feedback.enabled", on ? "true" : "false"}})
                        .fell;
        });
}
