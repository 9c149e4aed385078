// S8 of issue 6: pushes while walking, the gait walking on the step planner's adapted steps
// (walking_control.step_plan.enabled: step timing and location adaptation) vs the CPG's fixed
// steps, in the full lockstep simulator with the real group.
//
// The fused angle feedback (walking_control.feedback) is on in every trial, as the fused-angle
// paper ran it with capture steps: the plan's step timing in place of the feedback's timing term
// (step_plan.supersedes_timing_feedback), every other mechanism as configured.
// Every trial: stand 2 s, walk forward at 0.1 m/s, a 0.1 s push of the trunk at t = 6.25 s (the
// same gait phase in every trial, as the runs are deterministic), stop at 10 s, stand until 12 s;
// survived = SIM_TRUTH never reports a fall.
//  - StepPlanner.RightPushOnOff (in the suite): 2.5 N s to the right, survived with adaptation and
//    not without.
//  - StepPlanner.S8PushTable (STRIDE_S8_TABLE=1; ~50 trials, ~14 min, longer than ctest's timeout:
//    run the binary itself, `tools/netns/stride-netns build/bin/integration_test_push_recovery
//    --gtest_filter=StepPlanner.S8PushTable`): bisection of the largest survivable impulse in
//    four directions (STRIDE_S8_DIRS=forward,left,... for some), adaptation on and off, printed
//    as a table with the on/off ratios and written to build/test-runs/s8_push_table.txt.

#include <gtest/gtest.h>

#include <stride/sim_truth_t.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "harness.hpp"

using namespace stride::testing;

namespace {

constexpr double kPushDuration_s = 0.1;

// config/processes.yaml with the gait walking on the step plan (adaptation on) or on the CPG's
// fixed steps (off); the fused angle feedback stays on either way (issue 6). STRIDE_S8_FEEDBACK=0
// turns it off for comparison with the open-loop gait.
std::string configWithStepPlan(bool enabled) {
    const char* fb_env = std::getenv("STRIDE_S8_FEEDBACK");
    const bool feedback = fb_env == nullptr || std::string(fb_env) != "0";
    return writeConfig(std::string("processes-step-plan-") + (enabled ? "on" : "off") +
                           (feedback ? "" : "-open-loop"),
                       {{"walking_control.step_plan.enabled", enabled ? "true" : "false"},
                        {"walking_control.feedback.enabled", feedback ? "true" : "false"}});
}

// One trial; true when the robot never fell.
bool survives(bool adaptation, double dir_x, double dir_y, double impulse_ns) {
    const double force = impulse_ns / kPushDuration_s;
    char name[128];
    std::snprintf(name, sizeof name, "s8_%s_%+.0f_%+.0f_%.2f", adaptation ? "on" : "off", dir_x,
                  dir_y, impulse_ns);
    const std::string scen = runDir() + "/" + name + ".scenario.yaml";
    {
        std::ofstream f(scen);
        f << "name: " << name << "\nduration_s: 12\nevents:\n"
          << "  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}\n"
          << "  - {t: 6.25, push: {force_n: [" << dir_x * force << ", " << dir_y * force
          << ", 0], duration_s: " << kPushDuration_s << "}}\n"
          << "  - {t: 10.0, stop: {}}\n";
    }
    const auto run = runGroup(name, scen, {"CONFIG=" + configWithStepPlan(adaptation)});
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
    // 2.5 N s: in the middle of the S8 table's gap (fused angle feedback on: adaptation on
    // survives 3.12 N s, off falls at 1.75 N s).
    const bool on = survives(true, 0, -1, 2.5);
    const bool off = survives(false, 0, -1, 2.5);
    std::printf("2.5 N s push to the right while walking: step adaptation on %s, off %s\n",
                on ? "survived" : "fell", off ? "survived" : "fell");
    EXPECT_TRUE(on);
    EXPECT_FALSE(off);

    // Footprints, CoM and DCM (like the step-timing paper's Fig. 2) of the recovered run.
    drawAndCheckPlots(runDir() + "/s8_on_+0_-1_2.50", {"footsteps", "com_dcm"});
}

TEST(StepPlanner, S8PushTable) {
    if (std::getenv("STRIDE_S8_TABLE") == nullptr) GTEST_SKIP() << "set STRIDE_S8_TABLE=1";
    pushImpulseTable(
        "S8: largest survivable push impulse while walking at 0.1 m/s (0.1 s push at t = 6.25 s)",
        "adaptation", "STRIDE_S8_DIRS", "s8_push_table.txt", survives);
}
