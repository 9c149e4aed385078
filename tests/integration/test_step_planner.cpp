// step_planner in the real process group (issue 6): with WALK_CMD walk=true vx=0.1 m/s
// (config/scenarios/planner_walk.yaml) STEP_PLAN is valid while walking and invalid otherwise,
// published at 200 Hz, within the step bounds of the configuration, and its nominal values are
// stage 1 (eq. 9–10) for the commanded velocity, computed here independently from the resolved
// configuration. Whether the robot walks is the gait's business: not asserted.

#include <gtest/gtest.h>

#include <stride/gait_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_truth_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "harness.hpp"

using namespace stride::testing;

namespace {

// "section.key" -> value of a resolved configuration file (two-level YAML written by the process).
std::map<std::string, double> readResolved(const std::string& path) {
    std::map<std::string, double> out;
    std::istringstream in(readFile(path));
    std::string line, section;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        const std::size_t indent = line.find_first_not_of(' ');
        const std::string key = line.substr(indent, colon - indent);
        const std::string value = line.substr(colon + 1);
        if (indent == 0 && value.find_first_not_of(' ') == std::string::npos) {
            section = key;
            continue;
        }
        if (indent == 0) section.clear();
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (end != value.c_str()) out[(section.empty() ? "" : section + ".") + key] = v;
    }
    return out;
}

constexpr int64_t kWalkStart_us = 2'000'000, kWalkStop_us = 8'000'000;

}  // namespace

TEST(StepPlanner, PlansWhileWalkingAt200HzWithinBoundsAndNominalAsStage1) {
    const auto run = runGroup("step_planner_walk", "planner_walk");
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    const LogReader log(run.logPath());
    const auto plans = log.decode<stride::step_plan_t>("STEP_PLAN");
    ASSERT_GT(plans.size(), 1000u);

    const std::string cfg_path = run.dir + "/config/step_planner.yaml";
    auto cfg = readResolved(cfg_path);
    for (const char* k :
         {"lipm.com_height_m", "lipm.gravity_m_s2", "nominal.pelvis_width_m",
          "nominal.step_length_min_m", "nominal.step_length_max_m", "nominal.step_width_min_m",
          "nominal.step_width_max_m", "nominal.step_duration_min_s", "nominal.step_duration_max_s",
          "swing.max_height_m", "adaptation.min_time_to_touchdown_s", "swing_samples", "rate_hz"})
        ASSERT_TRUE(cfg.count(k)) << k << " missing in " << cfg_path;
    const double omega = std::sqrt(cfg["lipm.gravity_m_s2"] / cfg["lipm.com_height_m"]);
    const double lp = cfg["nominal.pelvis_width_m"];
    const double l_min = cfg["nominal.step_length_min_m"], l_max = cfg["nominal.step_length_max_m"];
    const double w_min = cfg["nominal.step_width_min_m"], w_max = cfg["nominal.step_width_max_m"];
    const double t_min = cfg["nominal.step_duration_min_s"],
                 t_max = cfg["nominal.step_duration_max_s"];
    const double margin = cfg["adaptation.min_time_to_touchdown_s"];
    const double z_max = cfg["swing.max_height_m"];
    ASSERT_TRUE(cfg.count("limit_cycle.max_deviation_m")) << "resolved config lacks limit_cycle";
    const double max_dev = cfg["limit_cycle.max_deviation_m"];
    ASSERT_TRUE(cfg.count("step_model.max_gain_ratio")) << "resolved config lacks step_model";
    const double max_ratio = cfg["step_model.max_gain_ratio"];
    const int samples = static_cast<int>(cfg["swing_samples"]);
    ASSERT_EQ(cfg["rate_hz"], 200.0);

    // Stage 1 for v = (0.1, 0): eq. (7)–(8) B_l = max(L_min/v, T_min), B_u = min(L_max/v, T_max)
    // (L_min < 0: no lower bound from the length; v_y = 0: no lateral bound), eq. (9) the middle,
    // eq. (10) b_x = L/(τ−1), b_y = (−1)^n l_p/(1+τ), + for left stance (the DCM ends l_p/(1+τ)
    // from the new foot towards the stance foot).
    const double v = 0.1;
    const double b_l = std::max(l_min / v, t_min), b_u = std::min(l_max / v, t_max);
    const double t_nom = 0.5 * (b_l + b_u);
    const double l_nom = v * t_nom, tau = std::exp(omega * t_nom);
    std::printf("stage 1 for vx = %.2f m/s: T_nom %.4f s, L_nom %.4f m, b_nom (%.4f, ±%.4f) m\n", v,
                t_nom, l_nom, l_nom / (tau - 1.0), lp / (1.0 + tau));

    // Published every 5 ms tick of simulated time, valid exactly while walking is commanded.
    int n_valid = 0, n_valid_in_window = 0, n_overdue = 0, n_adapted_t = 0, n_adapted_u = 0;
    int max_step = -1;
    double t_lo = 1e9, t_hi = -1e9, ux_lo = 1e9, ux_hi = -1e9, uy_abs_lo = 1e9, uy_abs_hi = -1e9;
    int n_lost_by_logger = 0;
    for (std::size_t i = 0; i < plans.size(); ++i) {
        const auto& p = plans[i];
        // On the 5 ms grid while walking. A gap of whole ticks is a datagram lcm-logger 1.3.1
        // lost (it drops when starved; see LoggerConfig::realtime_priority); that the planner
        // itself ran every tick is checked below from its own tick count.
        if (i > 0 && p.utime > kWalkStart_us && p.utime <= kWalkStop_us) {
            const int64_t gap = p.utime - plans[i - 1].utime;
            EXPECT_TRUE(gap >= 5000 && gap % 5000 == 0)
                << "STEP_PLAN off the 5 ms grid at " << p.utime << " (gap " << gap << " us)";
            if (gap > 5000) {
                n_lost_by_logger += static_cast<int>(gap / 5000 - 1);
                std::printf("  STEP_PLAN missing from the log before t = %.3f s (%lld us gap)\n",
                            p.utime * 1e-6, static_cast<long long>(gap));
            }
        }
        // WALK_CMD reaches the planner within a tick or two of the scenario's event.
        if (p.utime < kWalkStart_us || p.utime > kWalkStop_us + 20'000) {
            EXPECT_FALSE(p.valid) << "valid plan while standing at t = " << p.utime * 1e-6;
        }
        if (!p.valid) continue;
        ++n_valid;
        if (p.utime >= kWalkStart_us + 20'000 && p.utime < kWalkStop_us) ++n_valid_in_window;
        max_step = std::max(max_step, p.step_index);
        const double side = p.support_foot == 0 ? -1.0 : 1.0;  // left stance: landing at −l_p
        SCOPED_TRACE("t = " + std::to_string(p.utime * 1e-6) + " s, step " +
                     std::to_string(p.step_index));

        EXPECT_EQ(p.qp_status, 0);
        // Nominal values: stage 1 of the commanded velocity.
        EXPECT_NEAR(p.nominal_step_duration_s, t_nom, 1e-9);
        EXPECT_NEAR(p.nominal_landing_pos_m[0], l_nom, 1e-9);
        EXPECT_NEAR(p.nominal_landing_pos_m[1], side * lp, 1e-9);
        EXPECT_NEAR(p.nominal_dcm_offset_m[0], l_nom / (tau - 1.0), 1e-9);
        EXPECT_NEAR(p.nominal_dcm_offset_m[1], -side * lp / (1.0 + tau), 1e-9);

        // Constraints of eq. (14): T in [T_min, T_max] and never in the past; an overdue step
        // (the gait touches down later than T_max) is the one documented exception.
        const bool overdue = p.time_in_step_s + margin > t_max;
        if (overdue) ++n_overdue;
        if (!overdue) {
            EXPECT_GE(p.step_duration_s, t_min - 1e-9);
            EXPECT_LE(p.step_duration_s, t_max + 1e-9);
        }
        EXPECT_GE(p.step_duration_s, p.time_in_step_s - 1e-9);
        EXPECT_NEAR(p.time_to_touchdown_s, p.step_duration_s - p.time_in_step_s, 1e-9);
        EXPECT_GE(p.landing_pos_m[0], l_min - 1e-9);
        EXPECT_LE(p.landing_pos_m[0], l_max + 1e-9);
        EXPECT_GE(side * p.landing_pos_m[1], w_min - 1e-9);
        EXPECT_LE(side * p.landing_pos_m[1], w_max + 1e-9);
        // Eq. (13) holds: u + b = (ξ − u0) e^{−ω0 t} τ, ξ the DCM planned on: the measured one
        // minus the gait's learned limit-cycle deviation (bounded by max_deviation_m), the rest
        // of its deviation from the LIPM's ξ_nom(t) scaled by the step model's ratio in
        // [0, max_gain_ratio]: |ξ − ξ_nom − e| = r |ξ_mea − ξ_nom − e|.
        const double growth = std::exp(omega * (p.step_duration_s - p.time_in_step_s));
        const double to_nominal_end =
            std::exp(omega * (p.time_in_step_s - p.nominal_step_duration_s));
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(p.landing_pos_m[k] + p.dcm_offset_m[k], p.planned_dcm_m[k] * growth, 1e-6);
            const double xi_nom =
                (p.nominal_landing_pos_m[k] + p.nominal_dcm_offset_m[k]) * to_nominal_end;
            EXPECT_LE(
                std::abs(p.planned_dcm_m[k] - xi_nom),
                max_dev + max_ratio * (std::abs(p.measured_dcm_m[k] - xi_nom) + max_dev) + 1e-6);
        }

        // Swing samples: from now to touchdown, ending at the landing point, 0 ≤ z ≤ Z_max.
        ASSERT_EQ(p.num_swing_samples, samples);
        if (samples > 0) {
            EXPECT_NEAR(p.swing_time_s[0], 0.0, 1e-12);
            EXPECT_NEAR(p.swing_time_s[samples - 1], p.time_to_touchdown_s, 1e-9);
            EXPECT_NEAR(p.swing_pos_m[samples - 1][0], p.landing_pos_m[0], 1e-6);
            EXPECT_NEAR(p.swing_pos_m[samples - 1][1], p.landing_pos_m[1], 1e-6);
            for (int k = 0; k < samples; ++k) {
                EXPECT_GE(p.swing_pos_m[k][2], -1e-6);
                EXPECT_LE(p.swing_pos_m[k][2], z_max + 1e-6);
            }
        }
        t_lo = std::min(t_lo, p.step_duration_s);
        t_hi = std::max(t_hi, p.step_duration_s);
        ux_lo = std::min(ux_lo, p.landing_pos_m[0]);
        ux_hi = std::max(ux_hi, p.landing_pos_m[0]);
        uy_abs_lo = std::min(uy_abs_lo, std::abs(p.landing_pos_m[1]));
        uy_abs_hi = std::max(uy_abs_hi, std::abs(p.landing_pos_m[1]));
        n_adapted_t += std::abs(p.step_duration_s - p.nominal_step_duration_s) > 1e-3;
        n_adapted_u += std::abs(p.landing_pos_m[0] - p.nominal_landing_pos_m[0]) > 1e-3 ||
                       std::abs(p.landing_pos_m[1] - p.nominal_landing_pos_m[1]) > 1e-3;
    }
    // 200 Hz over the walking window, up to the few datagrams the logger lost (at most 1 %).
    const double window_s = (kWalkStop_us - kWalkStart_us - 20'000) * 1e-6;
    EXPECT_NEAR(n_valid_in_window / window_s, 200.0, 2.0);
    EXPECT_LE(n_lost_by_logger, static_cast<int>(0.01 * 200.0 * window_s))
        << "lcm-logger lost too many STEP_PLAN messages";
    EXPECT_GE(max_step, 3) << "the planner never switched support";
    std::printf("STEP_PLAN: %zu messages, %d valid (%.1f Hz while walking), %d steps\n",
                plans.size(), n_valid, n_valid_in_window / window_s, max_step + 1);
    std::printf(
        "  T in [%.3f, %.3f] s (bounds [%.2f, %.2f]); u_x in [%.3f, %.3f] m; |u_y| in [%.3f, %.3f] "
        "m\n",
        t_lo, t_hi, t_min, t_max, ux_lo, ux_hi, uy_abs_lo, uy_abs_hi);
    std::printf(
        "  cycles with T adapted (>1 ms from nominal): %d, landing adapted (>1 mm): %d, overdue: "
        "%d\n",
        n_adapted_t, n_adapted_u, n_overdue);

    // The planner's own status: compute time and rejected inputs, and its tick count, which
    // must grow by one per 5 ms of simulated time while walking (it publishes on every tick).
    const stride::proc_status_t* prev_status = nullptr;
    int status_intervals_checked = 0;
    const auto statuses = log.decode<stride::proc_status_t>("PROC_STATUS");
    for (const auto& s : statuses) {
        if (s.process != "step_planner") continue;
        if (prev_status && prev_status->utime >= kWalkStart_us && s.utime <= kWalkStop_us) {
            EXPECT_EQ(s.ticks - prev_status->ticks, (s.utime - prev_status->utime) / 5000)
                << "step_planner ticks between t = " << prev_status->utime * 1e-6 << " and "
                << s.utime * 1e-6 << " s";
            ++status_intervals_checked;
        }
        prev_status = &s;
        std::string counters;
        for (int i = 0; i < s.num_counters; ++i)
            counters += s.counter_name[i] + "=" + std::to_string(s.counter_value[i]) + " ";
        std::printf("  step_planner status: %s | %s\n", s.state.c_str(), counters.c_str());
    }
    EXPECT_GE(status_intervals_checked, 3) << "too few step_planner PROC_STATUS while walking";
    std::printf("  STEP_PLAN lost by lcm-logger while walking: %d\n", n_lost_by_logger);
}

// Issue 19 item 3: the shipped gait (config/overlays/closed-loop.yaml: the closed loop on the step
// plan) walks the demo course (config/scenarios/demo.yaml: forward, turn, sideways both ways,
// stop) without a fall, ends within 0.2 m of where the closed loop without the plan ends, and its
// step offsets stay off their limit (walking_control.step_plan.max_step_offset) most of the time.
// Both runs on the fast runner (the transport is tested elsewhere): ~2 x 45 s wall on an idle
// machine, more under load.
TEST(StepPlanner, DemoCourseOnThePlanEndsNearTheClosedLoopWithoutIt) {
    const std::string closed_loop = sourceDir() + "/config/overlays/closed-loop.yaml";
    const std::string no_plan = runDir() + "/no-step-plan.yaml";
    std::filesystem::create_directories(runDir());
    std::ofstream(no_plan) << "walking_control:\n  step_plan:\n    enabled: false\n";
    const auto on = runFast("demo_on_plan", "demo", {"CONFIG_OVERLAY=" + closed_loop});
    const auto off =
        runFast("demo_without_plan", "demo", {"CONFIG_OVERLAY=" + closed_loop + ":" + no_plan});
    ASSERT_EQ(on.exit_code, 0) << readFile(on.launcherLog());
    ASSERT_EQ(off.exit_code, 0) << readFile(off.launcherLog());
    const LogReader log_on(on.logPath()), log_off(off.logPath());
    const auto truth_on = log_on.decode<stride::sim_truth_t>("SIM_TRUTH");
    const auto truth_off = log_off.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth_on.size(), 10000u);
    ASSERT_GT(truth_off.size(), 10000u);
    for (const auto* truth : {&truth_on, &truth_off})
        for (const auto& t : *truth) ASSERT_FALSE(t.fallen) << "fell at t = " << t.utime * 1e-6;
    const auto& a = truth_on.back().base_pos_m;
    const auto& b = truth_off.back().base_pos_m;
    const double apart_m = std::hypot(a[0] - b[0], a[1] - b[1]);

    auto resolved = readResolved(on.dir + "/config/walking_control.yaml");
    const double max_offset[2] = {resolved["step_plan.max_step_offset"],
                                  resolved["step_plan.max_step_offset_lateral"]};
    ASSERT_GT(max_offset[0], 0.0);
    ASSERT_GT(max_offset[1], 0.0);
    int following = 0, off_limit = 0, at_limit_axis[2] = {0, 0};
    for (const auto& g : log_on.decode<stride::gait_state_t>("GAIT_STATE")) {
        if (!g.following_step_plan) continue;
        ++following;
        bool off_all = true;
        for (int k = 0; k < 2; ++k)
            if (std::abs(g.step_gcv_offset[k]) >= max_offset[k] - 1e-6) {
                off_all = false;
                ++at_limit_axis[k];
            }
        off_limit += off_all;
    }
    ASSERT_GT(following, 4000) << "the gait hardly followed the plan";
    // The planner's view of the undisturbed walk: landing - nominal RMS over the course (5-35 s).
    double sq[2] = {0, 0};
    int n_plan = 0;
    for (const auto& p : log_on.decode<stride::step_plan_t>("STEP_PLAN")) {
        if (!p.valid || p.utime < 5'000'000 || p.utime >= 35'000'000) continue;
        for (int k = 0; k < 2; ++k)
            sq[k] += std::pow(p.landing_pos_m[k] - p.nominal_landing_pos_m[k], 2);
        ++n_plan;
    }
    ASSERT_GT(n_plan, 5000);
    std::printf("demo course on the plan: landing - nominal RMS (5-35 s) x %.1f mm, y %.1f mm\n",
                1e3 * std::sqrt(sq[0] / n_plan), 1e3 * std::sqrt(sq[1] / n_plan));
    const double off_fraction = static_cast<double>(off_limit) / following;
    std::printf(
        "demo course: ends on the plan at (%.3f, %.3f) m, without it at (%.3f, %.3f) m: %.3f m "
        "apart; step offsets off their limits %.1f %% of %d following cycles (at the sagittal "
        "limit %.1f %%, at the lateral %.1f %%)\n",
        a[0], a[1], b[0], b[1], apart_m, 100.0 * off_fraction, following,
        100.0 * at_limit_axis[0] / following, 100.0 * at_limit_axis[1] / following);
    EXPECT_LT(apart_m, 0.2);
    // Issue 19 asks for 95 %: 96.4 % measured with the DCM deadband and the lateral absorption
    // limit of closed-loop.yaml, 0.054 m apart (83.6 %, 0.197 m without both: the lateral DCM
    // scatters ~35 mm RMS about its limit cycle at touchdown, more than the 27 mm the lateral
    // offset allows).
    EXPECT_GE(off_fraction, 0.95);
}
