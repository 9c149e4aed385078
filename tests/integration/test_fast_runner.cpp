// The fast lockstep runner (processes/fast_runner, stride-fast): the same process classes hosted
// in one OS process over memq:// give the multi-process lockstep's payloads byte for byte, write
// a normal run folder whose log lcm-logplayer replays, and refuse what they cannot host.

#include <gtest/gtest.h>

#include <stride/sim_truth_t.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "harness.hpp"
#include "hosted_group.hpp"

using namespace stride::testing;

namespace {

// Walks forward closed loop on the step plan, pushed sideways while walking, then stops.
std::string walkScenario(const std::string& name) {
    const std::string scen = runDir() + "/" + name + ".scenario.yaml";
    std::filesystem::create_directories(runDir());
    std::ofstream(scen) << "name: " << name << "\nduration_s: 5.0\nevents:\n"
                        << "  - {t: 1.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}\n"
                        << "  - {t: 3.0, push: {force_n: [0, -12, 0], duration_s: 0.1}}\n"
                        << "  - {t: 4.5, stop: {}}\n";
    return scen;
}

}  // namespace

TEST(FastRunner, SplitsExecLinesAsTheShellAndRefusesShellScripts) {
    using stride::fast::splitCommandLine;
    EXPECT_EQ(splitCommandLine("/b/stride-sim --config a.yaml --config-overlay '' --x \"y z\""),
              (std::vector<std::string>{"/b/stride-sim", "--config", "a.yaml", "--config-overlay",
                                        "", "--x", "y z"}));
    EXPECT_EQ(splitCommandLine("  a\\ b  c"), (std::vector<std::string>{"a b", "c"}));
    EXPECT_THROW(splitCommandLine("prog | tee x"), std::invalid_argument);
    EXPECT_THROW(splitCommandLine("prog; other"), std::invalid_argument);
    EXPECT_THROW(splitCommandLine("prog 'open"), std::invalid_argument);
    EXPECT_THROW(splitCommandLine("prog $(date)"), std::invalid_argument);
}

TEST(FastRunner, RefusesAGroupItCannotHost) {
    // A program that is not a hostable process class: nothing starts, exit 2, the reason named.
    const std::string group = runDir() + "/fast-refuse.group.yaml";
    std::filesystem::create_directories(runDir());
    std::ofstream(group) << "group: refuse\nprocesses:\n  - name: other\n    exec: \"sleep 1\"\n";
    GroupRun run = prepareRun("fast-refuse");
    const int code = shell(binDir() + "/stride-fast " + group + " --out " + run.dir + " > " +
                           run.launcherLog() + " 2>&1");
    EXPECT_EQ(code, 2);
    EXPECT_NE(readFile(run.launcherLog()).find("program 'sleep' cannot be hosted"),
              std::string::npos)
        << readFile(run.launcherLog());
}

TEST(FastRunner, GivesTheMultiProcessLockstepsPayloadsByteForByte) {
    const std::string scen = walkScenario("fast-vs-multi");
    const std::string cfg =
        writeConfig("fast-vs-multi", {{"walking_control.feedback.enabled", "true"},
                                      {"walking_control.step_plan.enabled", "true"}});
    // The multi-process lockstep whatever STRIDE_RUNNER says.
    GroupRun multi = prepareRun("fast-vs-multi-launch");
    multi.exit_code = shell(launchCommand(multi, scen, {"CONFIG=" + cfg}, "sim") + " > " +
                            multi.launcherLog() + " 2>&1");
    auto fast = runFast("fast-vs-multi-fast", scen, {"CONFIG=" + cfg});
    ASSERT_EQ(multi.exit_code, 0) << readFile(multi.launcherLog());
    ASSERT_EQ(fast.exit_code, 0) << readFile(fast.launcherLog());

    // The run folder of a launched run: the resolved group, every process's resolved
    // configuration (identical to the launched run's), the status lines.
    EXPECT_TRUE(std::filesystem::exists(fast.dir + "/group.yaml"));
    EXPECT_NE(readFile(fast.dir + "/launcher.log").find("group stopped"), std::string::npos);
    for (const char* p : {"sim", "servo_driver", "state_estimator", "step_planner",
                          "walking_control", "scenario"}) {
        const std::string f = std::string("/config/") + p + ".yaml";
        EXPECT_EQ(readFile(fast.dir + f), readFile(multi.dir + f)) << f;
    }
    // The robot walked and the log covers the scenario.
    LogReader lf(fast.logPath());
    const auto truth = lf.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth.size(), 4500u);
    EXPECT_GT(truth.back().base_pos_m[0] - truth.front().base_pos_m[0], 0.1) << "did not walk";
    for (const auto& t : truth) ASSERT_FALSE(t.fallen) << "fell at t=" << t.utime * 1e-6;

    // stride-logdiff: every message of the compared channels byte-identical; the multi-process
    // log may lack 1 % (lcm-logger can lose a datagram), the fast log none.
    const std::string diff = fast.dir + "/logdiff.txt";
    const int code = shell(binDir() + "/stride-logdiff " + multi.logPath() + " " + fast.logPath() +
                           " --channels JOINT_CMD,SERVO_CMD,EST_STATE,STEP_PLAN,GAIT_STATE,"
                           "SIM_TRUTH,IMU,SERVO_STATE,JOINT_STATE,WALK_CMD --max-missing 0.01 > " +
                           diff);
    std::printf("%s", readFile(diff).c_str());
    EXPECT_EQ(code, 0) << readFile(diff);
    for (const char* ch : {"JOINT_CMD", "SERVO_CMD", "EST_STATE"})
        EXPECT_NE(readFile(diff).find(std::string("identical ") + ch + ":"), std::string::npos)
            << ch;

    // lcm-logplayer replays the fast log: every message reaches a receiver.
    const std::string counts = fast.dir + "/replay-counts.txt";
    ASSERT_EQ(shell(sourceDir() + "/tools/netns/stride-netns bash -c 'nice -n -10 " + binDir() +
                    "/stride-lcm-count 3 > " + counts +
                    " & C=$!; sleep 0.5; lcm-logplayer -s 0.5 " + fast.logPath() + " && wait $C'"),
              0);
    std::map<std::string, long> received;
    std::istringstream in(readFile(counts));
    std::string ch;
    long n = 0;
    while (in >> ch >> n) received[ch] = n;
    for (const auto& c : lf.channels())
        EXPECT_EQ(received[c], static_cast<long>(lf.count(c))) << "replay lost messages on " << c;
}
