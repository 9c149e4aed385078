#pragma once
// What the robustness and fuzz tests share: the channels each process reads, counters of a
// PROC_STATUS, a walking scenario, and the checks that the robot kept walking.

#include <gtest/gtest.h>

#include <stride/group_status_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "harness.hpp"

namespace stride::testing {

inline void expectNeverFell(const LogReader& log) {
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth.size(), 1000u);
    for (const auto& t : truth) ASSERT_FALSE(t.fallen) << "fell at t=" << t.utime * 1e-6;
    EXPECT_GT(truth.back().base_pos_m[2], 0.35);
}

inline std::map<std::string, stride::proc_status_t> lastStatus(const LogReader& log) {
    std::map<std::string, stride::proc_status_t> out;
    for (auto& s : log.decode<stride::proc_status_t>("PROC_STATUS")) out[s.process] = s;
    return out;
}

inline int64_t counter(const stride::proc_status_t& s, const std::string& name) {
    for (int i = 0; i < s.num_counters; ++i)
        if (s.counter_name[i] == name) return s.counter_value[i];
    return 0;
}

inline std::string countersText(const stride::proc_status_t& s) {
    std::string out;
    for (int i = 0; i < s.num_counters; ++i)
        out += s.counter_name[i] + "=" + std::to_string(s.counter_value[i]) + " ";
    return out;
}

// The channels each process of config/groups/sim.yaml reads (its subscriptions in
// processes/*/main.cpp; SIM_CLOCK: every lockstep process).
inline const std::map<std::string, std::vector<std::string>>& readers() {
    static const std::map<std::string, std::vector<std::string>> r = {
        {"IMU", {"state_estimator"}},
        {"SERVO_STATE", {"servo_driver"}},
        {"SERVO_CMD", {"sim"}},
        {"JOINT_STATE", {"state_estimator"}},
        {"JOINT_CMD", {"servo_driver"}},
        {"EST_STATE", {"step_planner", "walking_control"}},
        {"GAIT_STATE", {"state_estimator", "step_planner"}},
        {"STEP_PLAN", {"walking_control"}},
        {"WALK_CMD", {"step_planner", "walking_control"}},
        {"SIM_TRUTH", {"scenario"}},
        {"SIM_CLOCK",
         {"sim", "servo_driver", "state_estimator", "step_planner", "walking_control", "scenario"}},
        {"SIM_SYNC", {"sim"}},
        {"NAV_GOAL", {"step_planner"}},
        {"SIM_CONTROL", {"sim"}},
        {"CALIB_CMD", {"state_estimator"}},
        {"ESTOP", {"servo_driver"}},
    };
    return r;
}

inline const std::vector<std::string> kProcesses = {
    "sim", "servo_driver", "state_estimator", "step_planner", "walking_control", "scenario"};

// A walking scenario: stand 2 s, walk forward at 0.1 m/s until walk_end_s, stand 3 s; a fall ends
// it 1 s later (so the scenario reads SIM_TRUTH, and a failing run is short).
inline std::string walkScenario(const std::string& name, double walk_end_s) {
    const std::string path = runDir() + "/" + name + ".scenario.yaml";
    std::filesystem::create_directories(runDir());
    std::ofstream f(path);
    f << "name: " << name << "\nduration_s: " << walk_end_s + 3.0
      << "\nend_after_fall_s: 1.0\nevents:\n"
      << "  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}\n"
      << "  - {t: " << walk_end_s << ", stop: {}}\n";
    return path;
}

inline std::string closedLoop() {
    return "CONFIG_OVERLAY=" + sourceDir() + "/config/overlays/closed-loop.yaml";
}

// Forward distance walked (trunk x, first to last SIM_TRUTH).
inline double walkedM(const LogReader& log) {
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    return truth.empty() ? 0.0 : truth.back().base_pos_m[0] - truth.front().base_pos_m[0];
}

inline void expectNoRestart(const LogReader& log) {
    for (const auto& g : log.decode<stride::group_status_t>("GROUP_STATUS")) {
        for (int i = 0; i < g.num_procs; ++i)
            EXPECT_EQ(g.restarts[i], 0) << g.name[i] << " restarted";
    }
}

}  // namespace stride::testing
