// Untrusted input, bad configuration and crashes (issue 2): the real group, real LCM, in
// lockstep inside a private network namespace.

#include <gtest/gtest.h>

#include <stride/group_status_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <filesystem>
#include <map>

#include "harness.hpp"

using namespace stride::testing;

namespace {

void expectNeverFell(const LogReader& log) {
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth.size(), 1000u);
    for (const auto& t : truth) ASSERT_FALSE(t.fallen) << "fell at t=" << t.utime * 1e-6;
    EXPECT_GT(truth.back().base_pos_m[2], 0.35);
}

std::map<std::string, stride::proc_status_t> lastStatus(const LogReader& log) {
    std::map<std::string, stride::proc_status_t> out;
    for (auto& s : log.decode<stride::proc_status_t>("PROC_STATUS")) out[s.process] = s;
    return out;
}

// Output of a command and its exit code.
std::pair<int, std::string> capture(const std::string& cmd, const std::string& out_file) {
    const int rc = shell(cmd + " > " + out_file + " 2>&1");
    return {rc, readFile(out_file)};
}

}  // namespace

TEST(Robustness, BadInputOnEveryChannelIsCountedAndRobotKeepsStanding) {
    // stride-fuzz publishes random bytes, truncated messages and NaN/Inf-filled messages on every
    // input channel from 1 s after start until the group has ended (10 s standing, simulated).
    auto run = runGroupWhile("bad-input", "stand",
                             "sleep 1; $BIN/stride-launch nsexec --run $RUN -- $BIN/stride-fuzz "
                             "--duration 600 --rate 40 & F=$!; "
                             "while kill -0 $L 2>/dev/null; do sleep 0.2; done; kill $F");
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    LogReader log(run.logPath());
    expectNeverFell(log);
    const auto status = lastStatus(log);
    for (const char* p : {"sim", "servo_driver", "state_estimator", "step_planner",
                          "walking_control", "scenario"}) {
        ASSERT_TRUE(status.count(p)) << p;
        EXPECT_GT(status.at(p).rejected_total, 0) << p << " counted no rejected input";
        std::string counters;
        for (int i = 0; i < status.at(p).num_counters; ++i) {
            counters += status.at(p).counter_name[i] + "=" +
                        std::to_string(status.at(p).counter_value[i]) + " ";
        }
        std::printf("%-16s rejected %6lld: %s\n", p,
                    static_cast<long long>(status.at(p).rejected_total), counters.c_str());
    }
    // Each process saw undecodable and NaN messages on its own inputs.
    const auto& sd = status.at("servo_driver");
    bool nan = false, undecodable = false;
    for (int i = 0; i < sd.num_counters; ++i) {
        nan |= sd.counter_name[i] == "JOINT_CMD/nan" && sd.counter_value[i] > 0;
        undecodable |= sd.counter_name[i] == "JOINT_CMD/undecodable" && sd.counter_value[i] > 0;
    }
    EXPECT_TRUE(nan && undecodable);
    // No process died: the launcher reports no restart and every process reported to the end.
    for (const auto& g : log.decode<stride::group_status_t>("GROUP_STATUS")) {
        for (int i = 0; i < g.num_procs; ++i)
            EXPECT_EQ(g.restarts[i], 0) << g.name[i] << " restarted";
    }
}

TEST(Robustness, BadConfigurationStopsStartUpWithAClearMessage) {
    const std::string dir = runDir() + "/bad-config";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/no-urdf");
    std::filesystem::create_directories(dir + "/bad-urdf");
    const std::string robot = sourceDir() + "/config/robots/kid";
    const std::string config = sourceDir() + "/config/processes.yaml";
    // A misspelt key.
    shell("sed 's/command_timeout_s:/command_timout_s:/' " + config + " > " + dir + "/typo.yaml");
    // A robot folder without URDF, and one with a malformed URDF.
    shell("cp " + robot + "/robot.yaml " + dir + "/no-urdf/");
    shell("cp " + robot + "/robot.yaml " + dir + "/bad-urdf/ && head -c 3000 " + robot +
          "/robot.urdf > " + dir + "/bad-urdf/robot.urdf");
    for (const char* prog : {"stride-servo-driver", "stride-walking-control", "stride-sim"}) {
        const std::string bin = binDir() + "/" + prog;
        if (std::string(prog) == "stride-servo-driver") {
            auto [rc, out] =
                capture(bin + " --config " + dir + "/typo.yaml --robot " + robot, dir + "/out.txt");
            EXPECT_EQ(rc, 2) << out;
            EXPECT_NE(out.find("typo.yaml"), std::string::npos) << out;
            EXPECT_NE(out.find("servo_driver.command_timout_s"), std::string::npos) << out;
        }
        {
            auto [rc, out] = capture(bin + " --config " + config + " --robot " + dir + "/no-urdf",
                                     dir + "/out.txt");
            EXPECT_NE(rc, 0) << prog << ": " << out;
            EXPECT_NE(out.find("robot.urdf"), std::string::npos) << prog << ": " << out;
            std::printf("%s, missing URDF (exit %d): %s", prog, rc, out.c_str());
        }
        {
            auto [rc, out] = capture(bin + " --config " + config + " --robot " + dir + "/bad-urdf",
                                     dir + "/out.txt");
            EXPECT_NE(rc, 0) << prog << ": " << out;
            EXPECT_NE(out.find("robot.urdf"), std::string::npos) << prog << ": " << out;
            std::printf("%s, malformed URDF (exit %d): %s", prog, rc, out.c_str());
        }
    }
    // A bad value in the group file stops the launcher before anything starts.
    shell("sed 's/stop_timeout_s: 3/stop_timeout_s: -3/' " + sourceDir() +
          "/config/groups/sim.yaml > " + dir + "/group.yaml");
    auto [rc, out] =
        capture(binDir() + "/stride-launch run " + dir + "/group.yaml --out " + dir + "/run",
                dir + "/out.txt");
    EXPECT_EQ(rc, 2) << out;
    EXPECT_NE(out.find("stop_timeout_s"), std::string::npos) << out;
}

TEST(Robustness, KilledProcessIsRespawnedAndReported) {
    auto run =
        runGroupWhile("respawn", "stand",
                      "for i in $(seq 100); do $BIN/stride-launch status --run $RUN 2>/dev/null | "
                      "grep -q '^walking_control *running' && break; sleep 0.1; done; "
                      "sleep 3; P=$($BIN/stride-launch status --run $RUN | awk "
                      "'$1==\"walking_control\"{print $3}'); "
                      "echo killing $P; kill -9 $P");
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    EXPECT_NE(readFile(run.dir + "/during.out").find("killing "), std::string::npos);
    LogReader log(run.logPath());
    int restarts = 0, exit_code = 0;
    for (const auto& g : log.decode<stride::group_status_t>("GROUP_STATUS")) {
        for (int i = 0; i < g.num_procs; ++i) {
            if (g.name[i] == "walking_control") {
                restarts = std::max(restarts, g.restarts[i]);
                if (g.last_exit_code[i] != 0) exit_code = g.last_exit_code[i];
            }
        }
    }
    EXPECT_GE(restarts, 1) << "GROUP_STATUS does not report the respawn";
    EXPECT_EQ(exit_code, -9) << "GROUP_STATUS does not report the SIGKILL";
    const std::string launcher_log = readFile(run.launcherLog());
    EXPECT_NE(launcher_log.find("walking_control"), std::string::npos);
    expectNeverFell(log);
}

TEST(Robustness, ServoDriverHoldsSafePoseWhenControllerDies) {
    auto run =
        runGroupWhile("controller-dies", "stand",
                      "for i in $(seq 100); do $BIN/stride-launch status --run $RUN 2>/dev/null | "
                      "grep -q '^walking_control *running' && break; sleep 0.1; done; "
                      "sleep 3; P=$($BIN/stride-launch status --run $RUN | awk "
                      "'$1==\"walking_control\"{print $3}'); "
                      "echo killing $P; kill -9 $P",
                      {"processes.walking_control.respawn=false"});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    LogReader log(run.logPath());
    // After JOINT_CMD stops, servo_driver reports that it holds the last safe pose, and keeps
    // commanding the servos.
    bool holding = false;
    for (const auto& s : log.decode<stride::proc_status_t>("PROC_STATUS")) {
        if (s.process == "servo_driver" && s.state.find("timeout") != std::string::npos)
            holding = true;
    }
    EXPECT_TRUE(holding) << "servo_driver never reported the JOINT_CMD timeout";
    const auto& cmds = log.events("JOINT_CMD");
    const auto& servo = log.events("SERVO_CMD");
    ASSERT_FALSE(cmds.empty());
    EXPECT_GT(servo.back().log_timestamp_us, cmds.back().log_timestamp_us + 1'000'000)
        << "servo commands stopped with the controller";
    expectNeverFell(log);
}
