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
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>

#include "harness.hpp"
#include "stride/logdiff/log_compare.hpp"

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

// A channel's encoded messages, in log order.
std::vector<stride::logdiff::Payload> payloads(const LogReader& log, const std::string& channel) {
    std::vector<stride::logdiff::Payload> out;
    for (const auto& e : log.events(channel)) out.push_back(e.data);
    return out;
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

namespace {
// The determinism scenario: stand 2 s, walk forward at 0.1 m/s, a 1.5 N s push to the right at
// 4.25 s (while walking: the push tests rely on exactly this, test_push_recovery.cpp), stop at
// 5.5 s, end at 6.5 s. The fused angle feedback and the step plan are on, so every controller
// path (feedback terms, timing, the planner's adaptation to the push) feeds the compared channels.
constexpr double kPushAt_s = 4.25, kPushImpulse_ns = 1.5, kPushDuration_s = 0.1;
constexpr double kRobotMass_kg = 6.4;  // config/robots/kid (DESIGN.md §4: about 6.5 kg)

GroupRun walkWithPush(const std::string& name) {
    const std::string scen = runDir() + "/" + name + ".scenario.yaml";
    std::filesystem::create_directories(runDir());
    {
        std::ofstream f(scen);
        f << "name: " << name << "\nduration_s: 6.5\nevents:\n"
          << "  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}\n"
          << "  - {t: " << kPushAt_s << ", push: {force_n: [0, "
          << -kPushImpulse_ns / kPushDuration_s << ", 0], duration_s: " << kPushDuration_s << "}}\n"
          << "  - {t: 5.5, stop: {}}\n";
    }
    const std::string cfg = writeConfig(name, {{"walking_control.feedback.enabled", "true"},
                                               {"walking_control.step_plan.enabled", "true"}});
    return runGroup(name, scen, {"CONFIG=" + cfg});
}

// The run walked (GAIT_STATE), was pushed (the CoM's lateral velocity changes by at least half of
// impulse / mass within the push: the feet's friction takes some) and did not fall.
void expectWalkedAndPushed(const LogReader& log, const std::string& name) {
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    ASSERT_GT(truth.size(), 6000u) << name;
    double vy_before = NAN, vy_after = NAN;
    for (const auto& t : truth) {
        ASSERT_FALSE(t.fallen) << name << " fell at t = " << t.utime * 1e-6;
        if (std::isnan(vy_before) && t.utime >= kPushAt_s * 1e6) vy_before = t.com_vel_m_s[1];
        if (std::isnan(vy_after) && t.utime >= (kPushAt_s + kPushDuration_s) * 1e6)
            vy_after = t.com_vel_m_s[1];
    }
    const double dv = vy_after - vy_before, full = -kPushImpulse_ns / kRobotMass_kg;
    std::printf("%s: CoM lateral velocity change over the push %.3f m/s (impulse / mass %.3f)\n",
                name.c_str(), dv, full);
    EXPECT_LT(dv, 0.5 * full) << name << ": the push did not reach the robot";
    std::size_t walking = 0;
    for (const auto& g : log.decode<stride::gait_state_t>("GAIT_STATE")) walking += g.walking;
    EXPECT_GT(walking, static_cast<std::size_t>(200 * 3.0)) << name << ": walked under 3 s";
}
}  // namespace

TEST(Group, TwoLockstepRunsAreIdentical) {
    auto a = walkWithPush("determinism-a");
    auto b = walkWithPush("determinism-b");
    ASSERT_EQ(a.exit_code, 0) << readFile(a.launcherLog());
    ASSERT_EQ(b.exit_code, 0) << readFile(b.launcherLog());
    LogReader la(a.logPath()), lb(b.logPath());
    expectWalkedAndPushed(la, "run a");
    expectWalkedAndPushed(lb, "run b");
    // Every message present in both logs must be byte-identical (matched by utime per channel,
    // over the span both runs cover: stride::logdiff::compareChannel); at most 1 % may be missing
    // from one (lcm-logger 1.3.1 can still lose a datagram now and then,
    // LoggerConfig::realtime_priority). The span must hold 99 % of the messages the channel's
    // rate gives over it (config/processes.yaml).
    const std::pair<const char*, double> channels[] = {
        {"JOINT_CMD", 200},  {"SERVO_CMD", 1000}, {"EST_STATE", 500}, {"STEP_PLAN", 200},
        {"GAIT_STATE", 200}, {"SIM_TRUTH", 1000}, {"IMU", 1000}};
    for (const auto& [ch, rate_hz] : channels) {
        ASSERT_GT(la.count(ch), 100u) << ch;
        ASSERT_GT(lb.count(ch), 100u) << ch;
        const auto c = stride::logdiff::compareChannel(ch, payloads(la, ch), payloads(lb, ch));
        std::printf("%s (%.0f expected at %.0f Hz)\n", stride::logdiff::describe(c).c_str(),
                    rate_hz * c.spanS(), rate_hz);
        EXPECT_GT(c.spanS(), 6.0) << ch << ": the runs do not cover the scenario";
        EXPECT_GE(static_cast<double>(c.compared), 0.99 * rate_hz * c.spanS()) << ch;
        EXPECT_EQ(c.differing, 0u) << ch << ": payloads differ between two lockstep runs";
        EXPECT_LE(c.only_a + c.only_b, c.compared / 100) << ch << ": too many messages lost";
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

TEST(Harness, StrideTestSetIsRefusedInCiAndAnnouncedOtherwise) {
    // STRIDE_TEST_SET rewrites the configuration of every test that calls writeConfig: with CI
    // set that is refused (the test fails), without it the override lands in the written file.
    const char* old_ci = std::getenv("CI");
    const std::string saved_ci = old_ci ? old_ci : "";
    setenv("STRIDE_TEST_SET", "walking_control.cpg.step_height=0.04", 1);
    setenv("CI", "true", 1);
    EXPECT_THROW(writeConfig("harness-test-set-ci", {}), std::runtime_error);
    unsetenv("CI");
    const std::string cfg = writeConfig("harness-test-set", {});
    EXPECT_EQ(YAML::LoadFile(cfg)["walking_control"]["cpg"]["step_height"].as<double>(), 0.04);
    unsetenv("STRIDE_TEST_SET");
    // Without it the key keeps the shipped file's state (processes.yaml lists only what differs
    // from the defaults: absent).
    const YAML::Node plain =
        YAML::LoadFile(writeConfig("harness-no-test-set", {}))["walking_control"]["cpg"];
    EXPECT_TRUE(!plain["step_height"] || plain["step_height"].as<double>() != 0.04);
    if (old_ci) setenv("CI", saved_ci.c_str(), 1);
}
