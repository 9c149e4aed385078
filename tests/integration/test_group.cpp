// The whole process group on real LCM, with the Bullet simulator, the launcher and lcm-logger,
// in lockstep inside a private network namespace (issue 2's acceptance tests).

#include <gtest/gtest.h>

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_truth_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numeric>

#include "harness.hpp"

using namespace stride::testing;

namespace {

struct Expected {
    std::string channel;
    double rate_hz;
};

// Rate of a channel over [t0, t1] of simulated time, from the messages' utime.
template <typename Msg>
void expectRate(const LogReader& log, const std::string& channel, double rate_hz, int64_t t0,
                int64_t t1) {
    const double r = log.rateHz<Msg>(channel, t0, t1);
    EXPECT_NEAR(r, rate_hz, 0.02 * rate_hz)
        << channel << " at " << r << " Hz, configured " << rate_hz;
}

std::map<std::string, std::vector<stride::proc_status_t>> statusByProcess(const LogReader& log) {
    std::map<std::string, std::vector<stride::proc_status_t>> out;
    for (auto& s : log.decode<stride::proc_status_t>("PROC_STATUS")) out[s.process].push_back(s);
    return out;
}

void expectStanding(const LogReader& log, double from_s) {
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth.size(), 1000u);
    std::vector<double> h;
    for (const auto& t : truth) {
        ASSERT_FALSE(t.fallen) << "fell at t=" << t.utime * 1e-6;
        if (t.utime >= from_s * 1e6) h.push_back(t.base_pos_m[2]);
    }
    const double mean = std::accumulate(h.begin(), h.end(), 0.0) / h.size();
    double var = 0;
    for (double x : h) var += (x - mean) * (x - mean);
    const double std_m = std::sqrt(var / h.size());
    EXPECT_GT(mean, 0.35) << "trunk too low for standing";
    EXPECT_LT(std_m, 0.002) << "trunk height not steady";
    EXPECT_LT(std::abs(h.back() - h.front()), 0.005) << "trunk height drifts";
}

}  // namespace

TEST(Group, StandsTenSecondsLogsEveryChannelAtRateAndReplays) {
    auto run = runGroup("stand", "stand");
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    LogReader log(run.logPath());
    expectStanding(log, 1.0);

    // Every channel at its configured rate (config/processes.yaml), over the whole-second window
    // [1 s, 10 s) of simulated time.
    const int64_t t0 = 1'000'000, t1 = 10'000'000;
    expectRate<stride::sim_clock_t>(log, "SIM_CLOCK", 1000, t0, t1);
    expectRate<stride::servo_state_t>(log, "SERVO_STATE", 1000, t0, t1);
    expectRate<stride::imu_t>(log, "IMU", 1000, t0, t1);
    expectRate<stride::sim_truth_t>(log, "SIM_TRUTH", 1000, t0, t1);
    expectRate<stride::servo_cmd_t>(log, "SERVO_CMD", 1000, t0, t1);
    expectRate<stride::joint_state_t>(log, "JOINT_STATE", 1000, t0, t1);
    expectRate<stride::est_state_t>(log, "EST_STATE", 500, t0, t1);
    expectRate<stride::step_plan_t>(log, "STEP_PLAN", 200, t0, t1);
    expectRate<stride::joint_cmd_t>(log, "JOINT_CMD", 200, t0, t1);
    expectRate<stride::gait_state_t>(log, "GAIT_STATE", 200, t0, t1);
    expectRate<stride::walk_cmd_t>(log, "WALK_CMD", 100, t0, t1);
    const auto status = statusByProcess(log);
    for (const char* p : {"sim", "servo_driver", "state_estimator", "step_planner",
                          "walking_control", "scenario"}) {
        ASSERT_TRUE(status.count(p)) << "no PROC_STATUS from " << p;
        int64_t n = 0;
        for (const auto& s : status.at(p)) n += (s.utime >= t0 && s.utime < t1);
        EXPECT_NEAR(n, 9, 1) << p << " PROC_STATUS at 1 Hz";
        EXPECT_EQ(status.at(p).back().rejected_total, 0) << p << " rejected inputs in a clean run";
    }

    // Replay: lcm-logplayer plays the log into a fresh network namespace where a receiver with
    // an unbounded queue counts every message per channel.
    const std::string counts = run.dir + "/replay-counts.txt";
    const std::string cmd = sourceDir() + "/tools/netns/stride-netns bash -c 'nice -n -10 " +
                            binDir() + "/stride-lcm-count 3 > " + counts +
                            " & C=$!; sleep 0.5; lcm-logplayer " + run.logPath() + " && wait $C'";
    ASSERT_EQ(shell(cmd), 0);
    std::map<std::string, long> received;
    {
        std::istringstream in(readFile(counts));
        std::string ch;
        long n;
        while (in >> ch >> n) received[ch] = n;
    }
    for (const auto& ch : log.channels()) {
        EXPECT_EQ(received[ch], static_cast<long>(log.count(ch)))
            << "replay lost messages on " << ch;
    }
}

TEST(Group, TwoLockstepRunsAreIdentical) {
    auto a = runGroup("determinism-a", "stand-short");
    auto b = runGroup("determinism-b", "stand-short");
    ASSERT_EQ(a.exit_code, 0) << readFile(a.launcherLog());
    ASSERT_EQ(b.exit_code, 0) << readFile(b.launcherLog());
    LogReader la(a.logPath()), lb(b.logPath());
    // Messages are matched by their time stamp (utime, the first field: bytes 8..15 after the
    // type fingerprint), not by position: lcm-logger 1.3.1 can still lose a datagram now and then
    // (LoggerConfig::realtime_priority), and one lost message must not shift every later
    // comparison. Every message present in both logs must be byte-identical; at most 1 % may be
    // missing from one. After the scenario ends the group shuts down on the wall clock, so only the
    // time span both runs cover is compared.
    auto utimeOf = [](const LogEvent& e) {
        int64_t t = 0;
        for (int k = 8; k < 16 && k < static_cast<int>(e.data.size()); ++k)
            t = (t << 8) | static_cast<uint8_t>(e.data[static_cast<std::size_t>(k)]);
        return t;
    };
    for (const char* ch : {"JOINT_CMD", "SERVO_CMD", "EST_STATE", "SIM_TRUTH", "IMU"}) {
        const auto& ea = la.events(ch);
        const auto& eb = lb.events(ch);
        ASSERT_GT(ea.size(), 100u) << ch;
        ASSERT_GT(eb.size(), 100u) << ch;
        std::map<int64_t, const LogEvent*> by_time;
        for (const auto& e : eb) by_time[utimeOf(e)] = &e;
        const int64_t end = std::min(utimeOf(ea.back()), utimeOf(eb.back()));
        std::size_t compared = 0, differing = 0, missing = 0;
        for (const auto& e : ea) {
            const int64_t t = utimeOf(e);
            if (t > end) break;
            auto it = by_time.find(t);
            if (it == by_time.end()) {
                ++missing;
                continue;
            }
            ++compared;
            differing += e.data != it->second->data;
        }
        const std::size_t in_b = static_cast<std::size_t>(std::count_if(
            eb.begin(), eb.end(), [&](const LogEvent& e) { return utimeOf(e) <= end; }));
        std::printf("%s: %zu messages compared, %zu differ, %zu only in run b, %zu only in run a\n",
                    ch, compared, differing, in_b - compared, missing);
        EXPECT_EQ(differing, 0u) << ch << ": payloads differ between two lockstep runs";
        EXPECT_LE(missing + (in_b - compared), compared / 100) << ch << ": too many messages lost";
    }
}

TEST(Group, ConfigOverlaysReachEveryProcess) {
    const std::string overlays = sourceDir() + "/config/overlays/closed-loop.yaml:" + sourceDir() +
                                 "/config/overlays/step-plan.yaml";
    auto run = runGroup("overlay", "stand-short", {"CONFIG_OVERLAY=" + overlays});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    // Every process names the merged files in its resolved configuration...
    for (const char* p :
         {"sim", "servo_driver", "state_estimator", "step_planner", "walking_control"}) {
        const std::string resolved = readFile(run.dir + "/config/" + p + ".yaml");
        EXPECT_NE(resolved.find("processes.yaml + " + sourceDir() +
                                "/config/overlays/closed-loop.yaml + " + sourceDir() +
                                "/config/overlays/step-plan.yaml"),
                  std::string::npos)
            << p << ": " << resolved.substr(0, 300);
    }
    // ...and walking_control ran with both switched on.
    const YAML::Node wc = YAML::LoadFile(run.dir + "/config/walking_control.yaml");
    EXPECT_TRUE(wc["feedback"]["enabled"].as<bool>());
    EXPECT_TRUE(wc["step_plan"]["enabled"].as<bool>());
}
