// The live tools against a running isolated group, through tools/stride exactly as a user types
// them in a second terminal (issue 14): one interactive group (`tools/stride launch sim
// --interactive --isolated`, isolated in its own namespace inside this test's), then
//   spy --once      lists every channel, IMU at its rate (1:1 with SERVO_STATE, 2:1 with
//   EST_STATE); push            appears on SIM_CONTROL and moves the base sideways; teleop --vx
//   makes the standing, waiting robot walk forward (SIM_TRUTH in the run's log); lcm-spy under
//   Xvfb: its table (read inside its JVM by a Java agent) lists the channels
//                   decoded with the stride types; a screenshot is kept in the run folder;
//   stop            ends the group; then a live tool on that run fails with a clear message.
#include <gtest/gtest.h>
#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <stride/sim_control_t.hpp>
#include <stride/sim_truth_t.hpp>
#include <stride/walk_cmd_t.hpp>
#include <thread>

#include "harness.hpp"

using namespace stride::testing;
namespace fs = std::filesystem;

namespace {

struct Out {
    int code = -1;
    std::string out, err;
};

class LiveGroup {
  public:
    explicit LiveGroup(const std::string& name) {
        const GroupRun r = prepareRun(name);
        base_ = r.dir;
        runs_ = base_ + "/runs";
        run_ = runs_ + "/interactive";
    }
    ~LiveGroup() {
        // A failed test must not leave the group running.
        if (running()) shell(binDir() + "/stride-launch shutdown --run " + run_ + " --timeout 20");
        if (const int pid = launcherPid(); pid > 0 && running()) kill(pid, SIGKILL);
    }
    const std::string& run() const { return run_; }
    const std::string& base() const { return base_; }
    // tools/stride with this build's binaries; runs/ is this test's folder.
    std::string stride() const {
        return "env STRIDE_BUILD_DIR=" + std::string(STRIDE_BINARY_DIR) +
               " STRIDE_RUNS_DIR=" + runs_ + " " + sourceDir() + "/tools/stride";
    }
    // `prefix`: environment and wrapper, e.g. "DISPLAY=:1 timeout 90".
    Out tool(const std::string& args, const std::string& prefix = "") {
        const std::string f = base_ + "/cmd" + std::to_string(++n_);
        Out o;
        o.code = shell(prefix + " " + stride() + " " + args + " > " + f + ".out 2> " + f + ".err");
        o.out = readFile(f + ".out");
        o.err = readFile(f + ".err");
        return o;
    }
    void start() {
        ASSERT_EQ(shell(stride() + " launch sim --interactive --isolated --out " + run_ + " > " +
                        base_ + "/launcher.out 2>&1 &"),
                  0);
    }
    std::map<std::string, std::string> record() const {
        std::map<std::string, std::string> kv;
        std::istringstream in(readFile(run_ + "/launcher.state"));
        for (std::string line; std::getline(in, line);) {
            const auto tab = line.find('\t');
            if (tab != std::string::npos) kv[line.substr(0, tab)] = line.substr(tab + 1);
        }
        return kv;
    }
    bool running() const {
        const auto r = record();
        return r.count("state") && r.at("state") == "running" && launcherPid() > 0 &&
               kill(launcherPid(), 0) == 0;
    }
    int launcherPid() const {
        const auto r = record();
        return r.count("launcher_pid") ? std::atoi(r.at("launcher_pid").c_str()) : 0;
    }

  private:
    std::string base_, runs_, run_;
    int n_ = 0;
};

// `spy --once --json`: channel -> its statistics; the last message's fields in *fields.
std::map<std::string, YAML::Node> spyChannels(const std::string& json, YAML::Node* message) {
    std::map<std::string, YAML::Node> ch;
    const YAML::Node j = YAML::Load(json);  // JSON is YAML
    for (std::size_t i = 0; i < j["channels"].size(); ++i)
        ch.emplace(j["channels"][i]["channel"].as<std::string>(), j["channels"][i]);
    if (message != nullptr) *message = j["message"];
    return ch;
}

// Rows of lcm-spy's table as the agent wrote them: channel -> column -> text.
std::map<std::string, std::map<std::string, std::string>> spyTable(const std::string& text) {
    std::map<std::string, std::map<std::string, std::string>> rows;
    std::istringstream in(text);
    std::vector<std::string> header;
    auto split = [](const std::string& line) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
        return f;
    };
    for (std::string line; std::getline(in, line);) {
        const auto f = split(line);
        if (header.empty()) {
            header = f;
            continue;
        }
        for (std::size_t k = 1; k < f.size() && k < header.size(); ++k)
            rows[f[0]][header[k]] = f[k];
    }
    return rows;
}

struct TruthSample {
    int64_t log_us;
    double x, y;
    bool fallen;
};

}  // namespace

TEST(LiveTools, SpyPushTeleopAndLcmSpyReachARunningIsolatedGroup) {
    LiveGroup g("live_tools");
    g.start();
    // The group is up once its simulated clock has passed 3 s (standing after the start-up
    // blend): asked through the spy, as a user would.
    double sim_t = 0.0;
    for (int i = 0; i < 120 && sim_t < 3.0; ++i) {
        const Out o =
            g.tool("spy " + g.run() + " --once --duration 0.5 --json --channel SIM_CLOCK");
        if (o.code == 0) {
            YAML::Node msg;
            spyChannels(o.out, &msg);
            if (msg && msg["fields"] && msg["fields"]["utime"])
                sim_t = msg["fields"]["utime"].as<double>() * 1e-6;
        }
        if (sim_t < 3.0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ASSERT_GE(sim_t, 3.0) << readFile(g.base() + "/launcher.out");
    EXPECT_EQ(g.record().at("isolated"), "1");

    // spy --once, without RUN_DIR: the newest running group in runs/.
    const Out spy = g.tool("spy --once --duration 2 --json --channel SIM_CLOCK");
    ASSERT_EQ(spy.code, 0) << spy.err;
    YAML::Node clock;
    auto ch = spyChannels(spy.out, &clock);
    for (const char* c :
         {"SIM_CLOCK", "SERVO_STATE", "IMU", "SIM_TRUTH", "SERVO_CMD", "JOINT_STATE", "EST_STATE",
          "STEP_PLAN", "JOINT_CMD", "GAIT_STATE", "PROC_STATUS", "GROUP_STATUS", "SIM_SYNC"})
        EXPECT_TRUE(ch.count(c)) << c << " not seen by the spy:\n" << spy.out;
    ASSERT_TRUE(ch.count("IMU") && ch.count("SERVO_STATE") && ch.count("EST_STATE")) << spy.out;
    EXPECT_EQ(ch["IMU"]["type"].as<std::string>(), "stride.imu_t");
    // Nobody drives yet: the interactive scenario sends no WALK_CMD of its own.
    EXPECT_FALSE(ch.count("WALK_CMD")) << spy.out;
    // IMU at its configured rate, 1 kHz of simulated time: as many as SERVO_STATE (1 kHz), twice
    // EST_STATE (500 Hz). Wall-clock rate = 1 kHz x the real-time factor of the run.
    const double imu_hz = ch["IMU"]["rate_hz"].as<double>();
    const double rtf = clock["fields"]["real_time_factor"].as<double>();
    std::printf(
        "spy: IMU %.1f Hz, SERVO_STATE %.1f Hz, EST_STATE %.1f Hz (real-time factor %.2f)\n",
        imu_hz, ch["SERVO_STATE"]["rate_hz"].as<double>(), ch["EST_STATE"]["rate_hz"].as<double>(),
        rtf);
    EXPECT_GT(imu_hz, 0.0);
    // --interactive paces the lockstep at wall-clock speed at most (max_real_time_factor 1.0;
    // load can only make it slower, and a lag of up to 0.1 s is caught up within a 1 s window).
    EXPECT_LE(rtf, 1.15);
    EXPECT_NEAR(imu_hz / ch["SERVO_STATE"]["rate_hz"].as<double>(), 1.0, 0.03);
    EXPECT_NEAR(ch["EST_STATE"]["rate_hz"].as<double>() / imu_hz, 0.5, 0.02);

    // push: 10 N sideways (+y) for 0.1 s, then let the robot settle.
    const Out push = g.tool("push " + g.run() + " --force-n 0,10,0 --duration 0.1");
    EXPECT_EQ(push.code, 0) << push.err;
    std::this_thread::sleep_for(std::chrono::seconds(2));
    // teleop, one-shot: 0.15 m/s forward for 4 s (then it sends stop).
    const Out teleop = g.tool("teleop " + g.run() + " --vx 0.15 --duration 4");
    EXPECT_EQ(teleop.code, 0) << teleop.err;
    std::this_thread::sleep_for(std::chrono::seconds(2));

    // lcm-spy under a virtual display (Xvfb picks a free display number).
    const std::string agent_dir = g.base() + "/agent";
    fs::create_directories(agent_dir);
    ASSERT_EQ(shell("cd " + agent_dir + " && javac -d . " + sourceDir() +
                    "/tests/integration/lcmspy/SpyTableDump.java && printf 'Premain-Class: "
                    "SpyTableDump\\n' > manifest.txt && jar cfm agent.jar manifest.txt "
                    "SpyTableDump*.class"),
              0)
        << "javac/jar (default-jdk-headless) missing?";
    const std::string xvfb = g.base() + "/xvfb";
    ASSERT_EQ(shell("Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3> " + xvfb +
                    ".display > " + xvfb + ".log 2>&1 & echo $! > " + xvfb + ".pid"),
              0);
    std::string display;
    for (int i = 0; i < 100 && display.empty(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::istringstream(readFile(xvfb + ".display")) >> display;
    }
    const int xvfb_pid = std::atoi(readFile(xvfb + ".pid").c_str());
    ASSERT_FALSE(display.empty()) << "Xvfb (apt-get install xvfb) did not start: "
                                  << readFile(xvfb + ".log");
    const std::string table = g.run() + "/lcm-spy-table";
    const Out lcmspy = g.tool("lcm-spy " + g.run(), "DISPLAY=:" + display +
                                                        " LCM_JVM_OPT=-javaagent:" + agent_dir +
                                                        "/agent.jar=" + table + ",6 timeout 90");
    kill(xvfb_pid, SIGTERM);
    EXPECT_EQ(lcmspy.code, 0) << lcmspy.out << lcmspy.err;
    auto rows = spyTable(readFile(table + ".txt"));
    for (const char* c : {"IMU", "SIM_TRUTH", "EST_STATE", "JOINT_CMD", "GAIT_STATE", "SIM_CLOCK",
                          "GROUP_STATUS"}) {
        ASSERT_TRUE(rows.count(c)) << c << " not in lcm-spy's table:\n" << readFile(table + ".txt");
        EXPECT_GT(std::atol(rows[c]["Num Msgs"].c_str()), 0) << c;
        EXPECT_EQ(rows[c]["Undecodable"], "0") << c;
    }
    EXPECT_NE(rows["IMU"]["Type"].find("imu_t"), std::string::npos) << rows["IMU"]["Type"];
    std::printf("lcm-spy: %zu channels in its table, IMU %s msgs at %s Hz (%s)\n", rows.size(),
                rows["IMU"]["Num Msgs"].c_str(), rows["IMU"]["Hz"].c_str(),
                rows["IMU"]["Type"].c_str());

    // stop, then the stopped run is refused with a clear error.
    const Out stop = g.tool("stop " + g.run());
    EXPECT_EQ(stop.code, 0) << stop.err;
    for (int i = 0; i < 200 && g.running(); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_FALSE(g.running());
    EXPECT_EQ(g.record().at("state"), "stopped");
    const Out late = g.tool("spy " + g.run() + " --once --duration 1");
    EXPECT_EQ(late.code, 1);
    EXPECT_NE(late.err.find("run " + g.run() + " (group 'sim') is not running: the group stopped"),
              std::string::npos)
        << late.err;
    EXPECT_EQ(late.out, "");

    // What the tools did, from the run's log.
    LogReader log(g.run() + "/log.lcmlog");
    const auto controls = log.decode<stride::sim_control_t>("SIM_CONTROL");
    ASSERT_EQ(controls.size(), 1u) << "one push expected on SIM_CONTROL";
    EXPECT_EQ(controls[0].command, stride::sim_control_t::PUSH);
    EXPECT_DOUBLE_EQ(controls[0].force_n[1], 10.0);
    EXPECT_DOUBLE_EQ(controls[0].duration_s, 0.1);
    const int64_t t_push = log.events("SIM_CONTROL")[0].log_timestamp_us;
    const auto walks = log.decode<stride::walk_cmd_t>("WALK_CMD");
    ASSERT_FALSE(walks.empty()) << "no WALK_CMD from teleop in the log";
    int walking = 0;
    for (const auto& w : walks) {
        EXPECT_EQ(w.source, "teleop");
        walking += w.walk ? 1 : 0;
    }
    EXPECT_GT(walking, 0);
    const int64_t t_walk0 = log.events("WALK_CMD").front().log_timestamp_us;
    const int64_t t_walk1 = log.events("WALK_CMD").back().log_timestamp_us;

    std::vector<TruthSample> truth;
    {
        const auto msgs = log.decode<stride::sim_truth_t>("SIM_TRUTH");
        const auto& ev = log.events("SIM_TRUTH");
        for (std::size_t i = 0; i < msgs.size(); ++i)
            truth.push_back({ev[i].log_timestamp_us, msgs[i].base_pos_m[0], msgs[i].base_pos_m[1],
                             msgs[i].fallen != 0});
    }
    ASSERT_FALSE(truth.empty());
    auto at = [&](int64_t t) {  // the last sample logged at or before t
        std::size_t k = 0;
        while (k + 1 < truth.size() && truth[k + 1].log_us <= t) ++k;
        return truth[k];
    };
    bool fell = false;
    for (const auto& s : truth) fell |= s.fallen;
    EXPECT_FALSE(fell) << "the robot fell";

    // The push moved the base sideways (+y); it stood still in the second before.
    const TruthSample p0 = at(t_push);
    double before = 0.0, after = 0.0;
    for (const auto& s : truth) {
        if (s.log_us >= t_push - 1'000'000 && s.log_us < t_push)
            before = std::max(before, std::abs(s.y - p0.y));
        if (s.log_us >= t_push && s.log_us < t_push + 1'500'000)
            after = std::max(after, s.y - p0.y);
    }
    std::printf("push: base y moved %.1f mm (%.2f mm in the second before)\n", after * 1e3,
                before * 1e3);
    EXPECT_LT(before, 0.002);
    EXPECT_GT(after, 0.003);

    // Teleop: the robot waited (standing) until the first WALK_CMD, then walked forward.
    const TruthSample w0 = at(t_walk0), w1 = truth.back();
    const TruthSample settled = at(t_push + 1'500'000);
    std::printf("teleop: base moved %.3f m forward, %.3f m sideways; %.3f m while waiting\n",
                w1.x - w0.x, w1.y - w0.y, std::abs(w0.x - settled.x));
    EXPECT_GT(w1.log_us, t_walk1) << "the log ends before teleop stopped";
    EXPECT_LT(std::abs(w0.x - settled.x), 0.01) << "the robot moved before teleop";
    EXPECT_GT(w1.x - w0.x, 0.1) << "teleop --vx 0.15 --duration 4 did not walk the robot forward";
    EXPECT_LT(std::abs(w1.y - w0.y), 0.5 * (w1.x - w0.x));
}
