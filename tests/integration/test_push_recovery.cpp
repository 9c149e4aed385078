// S8 of issue 6: pushes while walking, the gait walking on the step planner's adapted steps
// (walking_control.step_plan.enabled: step timing and location adaptation) vs the CPG's fixed
// steps, in the full lockstep simulator with the real group.
//
// Every trial runs the shipped gait (config/overlays/closed-loop.yaml: the fused angle feedback
// with the virtual slope, as the fused-angle paper ran it with capture steps: the plan's step
// timing in place of the feedback's timing term, step_plan.supersedes_timing_feedback), on the
// plan or with walking_control.step_plan.enabled false.
// Every trial: stand 2 s, walk forward at 0.1 m/s, a 0.1 s push of the trunk at t = 6.25 s (the
// same gait phase in every trial, as the runs are deterministic), stop at 10 s, stand until 12 s;
// survived = SIM_TRUTH never reports a fall.
//  - StepPlanner.RightPushOnOff (in the suite): 2.0 N s to the right, survived with adaptation and
//    not without.
//  - StepPlanner.S8PushTable (STRIDE_S8_TABLE=1; ~50 trials, ~14 min, longer than ctest's timeout:
//    run the binary itself, `tools/netns/stride-netns build/bin/integration_test_push_recovery
//    --gtest_filter=StepPlanner.S8PushTable`): bisection of the largest survivable impulse in
//    four directions (STRIDE_S8_DIRS=forward,left,... for some), adaptation on and off, printed
//    as a table with the on/off ratios and written to build/test-runs/s8_push_table.txt;
//    STRIDE_S8_PUSH_T_S=6.5 pushes half a step later (s8_push_table_t6.50.txt). On the fast
//    runner (STRIDE_RUNNER=fast) ~12 min per table.

#include <gtest/gtest.h>

#include <stride/sim_truth_t.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"

using namespace stride::testing;

namespace {

constexpr double kPushDuration_s = 0.1;

// The shipped gait (config/overlays/closed-loop.yaml: fused angle feedback and virtual slope on
// the step plan) with the plan (adaptation on) or without it (off: the CPG's fixed steps, the
// feedback's own timing term). STRIDE_S8_FEEDBACK=0: processes.yaml's open-loop gait instead,
// on or off the plan, for comparison.
std::vector<std::string> configWithStepPlan(bool enabled) {
    const char* fb_env = std::getenv("STRIDE_S8_FEEDBACK");
    if (fb_env != nullptr && std::string(fb_env) == "0")
        return {"CONFIG=" +
                writeConfig(
                    std::string("processes-step-plan-") + (enabled ? "on" : "off") + "-open-loop",
                    {{"walking_control.step_plan.enabled", enabled ? "true" : "false"},
                     {"walking_control.feedback.enabled", "false"}})};
    std::string overlay = sourceDir() + "/config/overlays/closed-loop.yaml";
    if (!enabled) {
        const std::string no_plan = runDir() + "/no-step-plan.yaml";
        std::filesystem::create_directories(runDir());
        std::ofstream(no_plan) << "walking_control:\n  step_plan:\n    enabled: false\n";
        overlay += ":" + no_plan;
    }
    return {"CONFIG_OVERLAY=" + overlay};
}

// The push time: 6.25 s (the table's), STRIDE_S8_PUSH_T_S for another gait phase (6.5 s: half a
// step later).
double pushTime() {
    const char* e = std::getenv("STRIDE_S8_PUSH_T_S");
    return e ? std::atof(e) : 6.25;
}

// One trial; true when the robot never fell.
bool survives(bool adaptation, double dir_x, double dir_y, double impulse_ns) {
    const double force = impulse_ns / kPushDuration_s;
    char name[128];
    const double t_push = pushTime();
    // The push time in the name only when it is not the table's (the plots below use the name).
    if (t_push == 6.25)
        std::snprintf(name, sizeof name, "s8_%s_%+.0f_%+.0f_%.2f", adaptation ? "on" : "off", dir_x,
                      dir_y, impulse_ns);
    else
        std::snprintf(name, sizeof name, "s8_t%.2f_%s_%+.0f_%+.0f_%.2f", t_push,
                      adaptation ? "on" : "off", dir_x, dir_y, impulse_ns);
    const std::string scen = runDir() + "/" + name + ".scenario.yaml";
    {
        std::ofstream f(scen);
        f << "name: " << name << "\nduration_s: 12\nevents:\n"
          << "  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}\n"
          << "  - {t: " << t_push << ", push: {force_n: [" << dir_x * force << ", " << dir_y * force
          << ", 0], duration_s: " << kPushDuration_s << "}}\n"
          << "  - {t: 10.0, stop: {}}\n";
    }
    const auto run = runGroup(name, scen, configWithStepPlan(adaptation));
    EXPECT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    const LogReader log(run.logPath());
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    EXPECT_GT(truth.size(), 10000u) << name;
    for (const auto& t : truth)
        if (t.fallen) {
            std::printf("  %s: fell at t = %.2f s\n", name, t.utime * 1e-6);
            std::fflush(stdout);
            return false;
        }
    std::printf("  %s: survived\n", name);
    std::fflush(stdout);
    return true;
}

}  // namespace

TEST(StepPlanner, RightPushOnOff) {
    // 2.0 N s: in the S8 table's gap on the shipped gait (closed-loop.yaml with the DCM deadband
    // and the lateral absorption limit: adaptation on survives 2.0 N s, off falls at 1.875 N s).
    const bool on = survives(true, 0, -1, 2.0);
    const bool off = survives(false, 0, -1, 2.0);
    std::printf("2.0 N s push to the right while walking: step adaptation on %s, off %s\n",
                on ? "survived" : "fell", off ? "survived" : "fell");
    EXPECT_TRUE(on);
    EXPECT_FALSE(off);

    // Footprints, CoM and DCM (like the step-timing paper's Fig. 2) of the recovered run.
    drawAndCheckPlots(runDir() + "/s8_on_+0_-1_2.00", {"footsteps", "com_dcm"});
}

TEST(StepPlanner, S8PushTable) {
    if (std::getenv("STRIDE_S8_TABLE") == nullptr) GTEST_SKIP() << "set STRIDE_S8_TABLE=1";
    char title[160], file[64];
    std::snprintf(title, sizeof title,
                  "S8: largest survivable push impulse while walking at 0.1 m/s (0.1 s push at t "
                  "= %.2f s)",
                  pushTime());
    std::snprintf(file, sizeof file,
                  pushTime() == 6.25 ? "s8_push_table.txt" : "s8_push_table_t%.2f.txt", pushTime());
    pushImpulseTable(title, "adaptation", "STRIDE_S8_DIRS", file, survives);
}
