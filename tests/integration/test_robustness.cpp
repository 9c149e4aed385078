// Untrusted input, bad configuration and crashes (issue 2): the real group, real LCM, in
// lockstep inside a private network namespace.

#include <gtest/gtest.h>

#include <stride/group_status_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <stride/sim_clock_t.hpp>

#include <filesystem>
#include <map>

#include "harness.hpp"
#include "robustness.hpp"

using namespace stride::testing;

namespace {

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
    // Each process saw malformed and NaN messages on its own inputs.
    const auto& sd = status.at("servo_driver");
    EXPECT_GT(counter(sd, "JOINT_CMD/nan"), 0);
    EXPECT_GT(counter(sd, "JOINT_CMD/malformed"), 0);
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
    // A misspelt key (one processes.yaml lists: it holds only what differs from the defaults).
    shell("sed 's/safe_compliance:/safe_complance:/' " + config + " > " + dir + "/typo.yaml");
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
            EXPECT_NE(out.find("servo_driver.safe_complance"), std::string::npos) << out;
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

TEST(Robustness, ForgedClockMovesNoProcessAndDoesNotEndTheScenario) {
    // Issue 13's second probe: at t = 4 s of the 10 s standing scenario, a SIM_CLOCK 30 s ahead
    // (the next step number), one far ahead with a consistent step, one from another simulator,
    // and a SIM_SYNC for every participant that says it is not due for 30 s.
    auto run = runGroupWhile(
        "forged-clock", "stand",
        waitUntilRunning() +
            "$BIN/stride-launch nsexec --run $RUN -- $BIN/stride-fuzz --mode forge-clock --start 4 "
            "--jump 30",
        // At most wall-clock pace: the forger joins ~1 s of wall time after the group starts, and
        // an unloaded lockstep group can be past t = 4 s by then (it then waits for a clock that
        // has stopped and says so).
        {"CONFIG_OVERLAY=" + sourceDir() + "/config/overlays/interactive.yaml"});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    const std::string during = readFile(run.dir + "/during.out");
    std::printf("%s", during.c_str());
    ASSERT_NE(during.find("forged at"), std::string::npos);
    LogReader log(run.logPath());
    // The scenario ran its 10 s; time moved by one step at a time all the way.
    const auto clocks = log.decode<stride::sim_clock_t>("SIM_CLOCK");
    ASSERT_FALSE(clocks.empty());
    int64_t live_max = 0;
    for (const auto& c : clocks)
        if (c.session == clocks.front().session && c.utime < 20'000'000)
            live_max = std::max(live_max, c.utime);
    EXPECT_GE(live_max, 9'900'000);
    const auto status = lastStatus(log);
    for (const auto& p : kProcesses) {
        ASSERT_TRUE(status.count(p)) << p;
        const auto& s = status.at(p);
        std::printf("%-16s t=%.3f s  %s\n", p.c_str(), s.utime * 1e-6, countersText(s).c_str());
        // No process jumped: its last report is within the scenario's time.
        EXPECT_LT(s.utime, 11'000'000) << p;
        // The next step's number with a far time; a consistent far step; another simulator.
        EXPECT_EQ(counter(s, "SIM_CLOCK/inconsistent"), 1) << p;
        EXPECT_EQ(counter(s, "SIM_CLOCK/not_next"), 1) << p;
        EXPECT_EQ(counter(s, "SIM_CLOCK/foreign"), 1) << p;
        EXPECT_EQ(counter(s, "SIM_CLOCK/resync"), 0) << p;
    }
    // Each participant's forged answer was refused by the simulator.
    int forged_syncs = 0;
    std::sscanf(during.substr(during.find("SIM_CLOCK, ") + 11).c_str(), "%d", &forged_syncs);
    EXPECT_EQ(forged_syncs, 5);  // servo_driver, state_estimator, step_planner, walking_control,
                                 // scenario
    EXPECT_EQ(counter(status.at("sim"), "SIM_SYNC/not_answer"), forged_syncs);
    // And the processes' PROC_STATUS times never ran ahead of the simulator.
    for (const auto& s : log.decode<stride::proc_status_t>("PROC_STATUS"))
        EXPECT_LT(s.utime, 11'000'000) << s.process;
    expectNoRestart(log);
    expectNeverFell(log);
}

TEST(Robustness, SimulatorDeathStopsTheGroupNamingIt) {
    // The simulator is essential (config/groups/sim.yaml): killed mid-run, the launcher stops
    // the group with a message naming it instead of waiting for a clock that will not come.
    auto run = runGroupWhile(
        "sim-dies", walkScenario("sim-dies", 60.0),
        waitUntilRunning() +
            "$BIN/stride-launch nsexec --run $RUN -- $BIN/stride-fuzz --mode wait "
            "--start 4; "
            "P=$($BIN/stride-launch status --run $RUN | awk '$1==\"sim\"{print $3}'); "
            "echo killing $P; T0=$(date +%s%N); kill -9 $P; "
            "while kill -0 $L 2>/dev/null; do sleep 0.02; done; "
            "echo group stopped after $(( ($(date +%s%N) - T0) / 1000000 )) ms",
        {closedLoop()});
    const std::string during = readFile(run.dir + "/during.out");
    const std::string launcher = readFile(run.launcherLog());
    std::printf("%s", during.c_str());
    EXPECT_NE(during.find("killing "), std::string::npos);
    EXPECT_EQ(run.exit_code, 128 + 9) << launcher;
    EXPECT_NE(launcher.find("stopping the group: essential process 'sim'"), std::string::npos)
        << launcher;
    EXPECT_NE(during.find("group stopped after"), std::string::npos);
}

TEST(Robustness, EveryRespawnedProcessRejoinsWhileWalking) {
    // kill -9 of each respawned process in turn while the robot walks (closed loop): each is
    // respawned, rejoins lockstep, and the robot keeps walking. The scenario is the run's script
    // (its end ends the run) and the simulator is essential: neither is respawned.
    const std::vector<std::string> victims = {"walking_control", "state_estimator", "servo_driver",
                                              "step_planner"};
    // One kill every 4 s of simulated time from t = 4 s, while walking (2 s .. 24 s).
    std::string during = waitUntilRunning();
    double t_kill = 4.0;
    for (const auto& v : victims) {
        during += "$BIN/stride-launch nsexec --run $RUN -- $BIN/stride-fuzz --mode wait --start " +
                  std::to_string(t_kill) + "; P=$($BIN/stride-launch status --run $RUN | awk " +
                  "'$1==\"" + v + "\"{print $3}'); echo killing " + v + " $P; kill -9 $P; ";
        t_kill += 4.0;
    }
    auto run =
        runGroupWhile("respawn-walk", walkScenario("respawn-walk", 24.0), during, {closedLoop()});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    std::printf("%s", readFile(run.dir + "/during.out").c_str());
    LogReader log(run.logPath());
    std::map<std::string, int> restarts, exit_code;
    for (const auto& g : log.decode<stride::group_status_t>("GROUP_STATUS")) {
        for (int i = 0; i < g.num_procs; ++i) {
            restarts[g.name[i]] = std::max(restarts[g.name[i]], g.restarts[i]);
            if (g.last_exit_code[i] != 0) exit_code[g.name[i]] = g.last_exit_code[i];
        }
    }
    for (const auto& v : victims) {
        EXPECT_EQ(restarts[v], 1) << v;
        EXPECT_EQ(exit_code[v], -9) << v;
    }
    // Every process reported to the end (each respawned one rejoined lockstep).
    const auto status = lastStatus(log);
    for (const auto& p : kProcesses) {
        ASSERT_TRUE(status.count(p)) << p;
        EXPECT_GE(status.at(p).utime, 25'000'000) << p << " stopped reporting";
    }
    expectNeverFell(log);
    const double walked = walkedM(log);
    std::printf("walked %.2f m\n", walked);
    EXPECT_GT(walked, 1.0);
}
