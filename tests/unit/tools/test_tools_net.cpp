// Tools on a real LCM bus (UDP multicast), each test in a fresh private network namespace
// (ctest runs this binary through tools/netns/stride-netns): stride-spy on live publishers and
// stride-launch with dummy process groups.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <stride/group_status_t.hpp>
#include <thread>

#include "stride/launcher/control.hpp"
#include "stride/launcher/netns.hpp"
#include "stride/launcher/proc_tree.hpp"
#include "stride/lcmschema/schema.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "subprocess.hpp"

namespace fs = std::filesystem;
namespace sl = stride::launcher;
namespace tt = stride::tools_test;

namespace {

const stride::lcmschema::Schema& schema() {
    static const auto s = stride::lcmschema::Schema::loadDirectory(STRIDE_LCM_SCHEMA_DIR);
    return s;
}

// Receives GROUP_STATUS in a background thread.
class StatusListener {
  public:
    StatusListener() {
        lc_.subscribe("GROUP_STATUS", &StatusListener::on, this);
        thread_ = std::thread([this] {
            while (!stop_) lc_.handleTimeout(20);
        });
    }
    ~StatusListener() {
        stop_ = true;
        thread_.join();
    }
    std::vector<stride::group_status_t> messages() {
        std::lock_guard<std::mutex> l(m_);
        return msgs_;
    }
    // The newest message in which process `name` satisfies pred.
    template <typename Pred>
    bool seen(const std::string& name, Pred&& pred) {
        for (const auto& s : messages())
            for (int i = 0; i < s.num_procs; ++i)
                if (s.name[static_cast<std::size_t>(i)] == name &&
                    pred(s, static_cast<std::size_t>(i)))
                    return true;
        return false;
    }

  private:
    void on(const lcm::ReceiveBuffer*, const std::string&, const stride::group_status_t* m) {
        std::lock_guard<std::mutex> l(m_);
        msgs_.push_back(*m);
    }
    lcm::LCM lc_;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::mutex m_;
    std::vector<stride::group_status_t> msgs_;
};

class Launcher {
  public:
    Launcher(const std::string& dir, const std::string& yaml, std::vector<std::string> extra = {},
             const std::string& run = "")
        : dir_(dir), run_(run.empty() ? dir + "/run" : run) {
        {
            std::ofstream f(dir + "/group.yaml");
            f << yaml;
        }
        std::vector<std::string> argv = {tt::bin("stride-launch"), "run", dir + "/group.yaml",
                                         "--out", run_};
        argv.insert(argv.end(), extra.begin(), extra.end());
        child_ = std::make_unique<tt::Child>(argv, dir + "/launcher.out");
    }
    ~Launcher() {
        if (child_->alive()) {
            child_->signal(SIGTERM);
            child_->wait(15.0);
        }
    }
    const std::string& run() const { return run_; }
    std::string sock() const { return run_ + "/control.sock"; }
    tt::Child& child() { return *child_; }
    std::string output() const { return tt::readFile(dir_ + "/launcher.out"); }
    std::string procLog(const std::string& name) const {
        return tt::readFile(run_ + "/logs/" + name + ".log");
    }
    sl::StatusReply status() const {
        try {
            return sl::parseStatus(sl::controlRequest(sock(), "status", 2.0));
        } catch (const std::exception& e) {
            sl::StatusReply r;
            r.error = e.what();
            return r;
        }
    }
    // Waits until every listed process is in `state`.
    bool waitState(const std::vector<std::string>& names, const std::string& state,
                   double timeout_s = 10.0) const {
        return tt::waitFor(
            [&] {
                const auto s = status();
                if (!s.ok) return false;
                for (const auto& n : names) {
                    const auto* p = s.find(n);
                    if (p == nullptr || p->state != state) return false;
                }
                return true;
            },
            timeout_s);
    }
    tt::Result client(const std::string& args) const {
        return tt::run(tt::bin("stride-launch") + " " + args + " --run " + run_);
    }

  private:
    std::string dir_, run_;
    std::unique_ptr<tt::Child> child_;
};

// Live processes whose command line is exactly `argv` (NUL-separated in /proc/PID/cmdline).
std::vector<pid_t> processesWithCmdline(const std::vector<std::string>& argv) {
    std::string want;
    for (const auto& a : argv) want += a + '\0';
    std::vector<pid_t> out;
    for (const auto& p : sl::scanProcesses()) {
        if (p.state == 'Z') continue;
        if (tt::readFile("/proc/" + std::to_string(p.pid) + "/cmdline") == want)
            out.push_back(p.pid);
    }
    return out;
}

// Processes still carrying the launcher's marker in their environment.
std::vector<pid_t> leftovers(pid_t launcher) {
    std::vector<pid_t> out;
    const std::string prefix = "STRIDE_LAUNCH_ID=" + std::to_string(launcher) + ":";
    for (const auto& p : sl::scanProcesses()) {
        if (p.state == 'Z') continue;
        std::ifstream f("/proc/" + std::to_string(p.pid) + "/environ", std::ios::binary);
        std::string item;
        while (std::getline(f, item, '\0'))
            if (item.rfind(prefix, 0) == 0) out.push_back(p.pid);
    }
    return out;
}

std::string uniqueSleep(int k) {
    // sleep accepts fractions: a unique argument identifies the test's processes.
    return std::to_string(1000 + k) + "." + std::to_string(getpid());
}

}  // namespace

TEST(NetNamespace, LoopbackMulticastIsSetUp) {
    EXPECT_TRUE(sl::hasMulticastRoute()) << "tests must run under tools/netns/stride-netns";
    lcm::LCM lc;
    EXPECT_TRUE(lc.good());
}

TEST(Spy, ReportsRateJitterTypeAndLastMessage) {
    const tt::TempDir tmp("spy_live");
    const std::string& dir = tmp.str();
    tt::Child fast({tt::bin("stride_test_publisher"), "IMU", "stride.imu_t", "200", "1000", "3"},
                   dir + "/fast.out");
    tt::Child slow(
        {tt::bin("stride_test_publisher"), "WALK_CMD", "stride.walk_cmd_t", "50", "250", "4"},
        dir + "/slow.out");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const auto r = tt::run(tt::bin("stride-spy") + " --once --duration 2 --json --channel IMU");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const YAML::Node j = YAML::Load(r.out);  // JSON is YAML
    std::map<std::string, YAML::Node> ch;
    for (std::size_t i = 0; i < j["channels"].size(); ++i) {
        const YAML::Node c = j["channels"][i];
        ch.emplace(c["channel"].as<std::string>(), c);
    }
    ASSERT_TRUE(ch.count("IMU")) << r.out;
    ASSERT_TRUE(ch.count("WALK_CMD")) << r.out;
    EXPECT_EQ(ch["IMU"]["type"].as<std::string>(), "stride.imu_t");
    EXPECT_EQ(ch["WALK_CMD"]["type"].as<std::string>(), "stride.walk_cmd_t");
    EXPECT_NEAR(ch["IMU"]["rate_hz"].as<double>(), 200.0, 10.0);
    EXPECT_NEAR(ch["WALK_CMD"]["rate_hz"].as<double>(), 50.0, 2.5);
    EXPECT_NEAR(ch["IMU"]["period_mean_ms"].as<double>(), 5.0, 0.25);
    EXPECT_GE(ch["IMU"]["period_max_ms"].as<double>(), 5.0 * 0.95);
    EXPECT_GE(ch["IMU"]["period_std_ms"].as<double>(), 0.0);
    EXPECT_GT(ch["IMU"]["bytes_per_s"].as<double>(), 0.0);
    EXPECT_NEAR(ch["IMU"]["count"].as<double>(), 400.0, 40.0);
    const YAML::Node m = j["message"];
    EXPECT_EQ(m["type"].as<std::string>(), "stride.imu_t");
    const auto seq = m["fields"]["seq"].as<int64_t>();
    EXPECT_GE(seq, 300);
    EXPECT_LT(seq, 1000);
    EXPECT_TRUE(m["fields"]["gyro_rad_s[2]"].IsDefined());
    EXPECT_TRUE(m["fields"]["temperature_c"].IsDefined());

    const auto t = tt::run(tt::bin("stride-spy") + " --once --duration 0.5 --channel WALK_CMD");
    EXPECT_EQ(t.exit_code, 0) << t.err;
    EXPECT_NE(t.out.find("stride.walk_cmd_t"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("  source"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("  vx_m_s"), std::string::npos) << t.out;
}

TEST(Launcher, RespawnAfterSigkillIsReportedInStatusAndLog) {
    const tt::TempDir tmp("launch_respawn");
    const std::string& dir = tmp.str();
    StatusListener lcm_status;
    Launcher l(dir, R"(group: respawn_test
processes:
  - name: worker
    exec: "sleep 60"
    respawn: true
  - name: oneshot
    exec: "sleep 61"
)");
    ASSERT_TRUE(l.waitState({"worker", "oneshot"}, "running")) << l.output();
    const auto before = l.status();
    const int pid = before.find("worker")->pid;
    ASSERT_GT(pid, 0);
    kill(pid, SIGKILL);
    ASSERT_TRUE(tt::waitFor(
        [&] {
            const auto s = l.status();
            const auto* p = s.find("worker");
            return p && p->state == "running" && p->pid != pid && p->restarts == 1;
        },
        10.0))
        << l.output();
    EXPECT_EQ(l.status().find("worker")->last_exit, -9);
    // On LCM: GROUP_STATUS shows the crash and the respawn.
    EXPECT_TRUE(tt::waitFor(
        [&] {
            return lcm_status.seen("worker", [](const stride::group_status_t& s, std::size_t i) {
                return s.restarts[i] == 1 && s.last_exit_code[i] == -9 && s.state[i] == "running" &&
                       s.group == "respawn_test";
            });
        },
        3.0));
    EXPECT_TRUE(lcm_status.seen("worker", [](const stride::group_status_t& s, std::size_t i) {
        return s.state[i] == "backoff" || s.restarts[i] == 1;  // published on change
    }));
    // Reported, not hidden: the launcher's stderr and the process's own log.
    EXPECT_NE(l.output().find("[worker] CRASHED: killed by signal 9 (SIGKILL)"), std::string::npos)
        << l.output();
    EXPECT_NE(l.procLog("worker").find("killed by signal 9 (SIGKILL)"), std::string::npos);
    EXPECT_NE(l.procLog("worker").find("respawning in 10 ms"), std::string::npos)
        << l.procLog("worker");
    EXPECT_NE(l.procLog("worker").find("start #2"), std::string::npos);

    // Not respawned: failed, and the crash is reported too.
    kill(before.find("oneshot")->pid, SIGKILL);
    ASSERT_TRUE(l.waitState({"oneshot"}, "failed")) << l.output();
    EXPECT_EQ(l.status().find("oneshot")->last_exit, -9);
    EXPECT_NE(l.output().find("[oneshot] FAILED: killed by signal 9"), std::string::npos);
    EXPECT_TRUE(tt::waitFor(
        [&] {
            return lcm_status.seen("oneshot", [](const stride::group_status_t& s, std::size_t i) {
                return s.state[i] == "failed";
            });
        },
        3.0));

    l.child().signal(SIGTERM);
    EXPECT_EQ(l.child().wait(15.0), 0) << l.output();
    EXPECT_TRUE(leftovers(l.child().pid()).empty());
}

TEST(Launcher, RespawnBackoffDoubles) {
    const tt::TempDir tmp("launch_backoff");
    const std::string& dir = tmp.str();
    Launcher l(dir, R"(group: backoff
processes:
  - name: crasher
    exec: "false"
    respawn: true
)");
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const auto s = l.status();
    ASSERT_TRUE(s.ok) << s.error;
    // 10 + 20 + 40 + ... ms: a handful of restarts in 1.5 s, not hundreds.
    EXPECT_GE(s.find("crasher")->restarts, 3);
    EXPECT_LE(s.find("crasher")->restarts, 15);
    EXPECT_EQ(s.find("crasher")->last_exit, 1);
    const std::string out = l.output();
    std::regex re("respawn #[0-9]+ in ([0-9]+) ms");
    std::vector<int> delays;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
         ++it)
        delays.push_back(std::stoi((*it)[1]));
    ASSERT_GE(delays.size(), 4u) << out;
    EXPECT_EQ(delays[0], 10);
    EXPECT_EQ(delays[1], 20);
    EXPECT_EQ(delays[2], 40);
    EXPECT_EQ(delays[3], 80);
    for (int d : delays) EXPECT_LE(d, 1000);
}

TEST(Launcher, StopReachesTheWholeProcessTree) {
    const tt::TempDir tmp("launch_tree");
    const std::string& dir = tmp.str();
    const std::string s1 = uniqueSleep(1), s2 = uniqueSleep(2), s3 = uniqueSleep(3),
                      s4 = uniqueSleep(4), s5 = uniqueSleep(5), s6 = uniqueSleep(6);
    {
        std::ofstream f(dir + "/tree.sh");
        f << "#!/bin/bash\n"
          << "sleep " << s1 << " &\n"                            // child
          << "bash -c 'sleep " << s2 << " & wait' &\n"           // grandchild
          << "setsid sleep " << s3 << " &\n"                     // left the process group
          << "(setsid bash -c 'sleep " << s4 << " & wait' &)\n"  // orphaned at once, own group
          << "nohup sleep " << s5
          << " >/dev/null 2>&1 &\n"
          // orphaned, own session, ignores SIGTERM: only the SIGKILL after stop_timeout_s ends it
          << "(setsid bash -c 'trap \"\" TERM; sleep " << s6 << "' &)\n"
          << "wait\n";
    }
    fs::permissions(dir + "/tree.sh", fs::perms::owner_all);
    Launcher l(dir, "group: tree\nprocesses:\n  - name: tree\n    exec: " + dir +
                        "/tree.sh\n    stop_signal: SIGTERM\n    stop_timeout_s: 2\n"
                        "  - name: bystander\n    exec: sleep 62\n");
    ASSERT_TRUE(l.waitState({"tree", "bystander"}, "running")) << l.output();
    ASSERT_TRUE(tt::waitFor(
        [&] {
            for (const auto& s : {s1, s2, s3, s4, s5, s6})
                if (processesWithCmdline({"sleep", s}).empty()) return false;
            return true;
        },
        5.0));
    const auto r = l.client("stop tree --timeout 10");
    EXPECT_EQ(r.exit_code, 0) << r.err << l.output();
    EXPECT_EQ(l.status().find("tree")->state, "stopped");
    for (const auto& s : {s1, s2, s3, s4, s5, s6})
        EXPECT_TRUE(processesWithCmdline({"sleep", s}).empty()) << "sleep " << s << " survived\n"
                                                                << l.output();
    EXPECT_NE(l.output().find("[tree] did not stop within 2 s: SIGKILL"), std::string::npos)
        << l.output();
    EXPECT_EQ(l.status().find("bystander")->state, "running");
    l.child().signal(SIGINT);
    EXPECT_EQ(l.child().wait(15.0), 0);
    EXPECT_TRUE(leftovers(l.child().pid()).empty());
}

TEST(Launcher, StopTimeoutEscalatesToSigkill) {
    const tt::TempDir tmp("launch_sigkill");
    const std::string& dir = tmp.str();
    Launcher l(dir, R"(group: stubborn
processes:
  - name: stubborn
    exec: "bash -c 'trap \"\" TERM INT; while true; do sleep 0.05; done'"
    stop_signal: SIGTERM
    stop_timeout_s: 1
)");
    ASSERT_TRUE(l.waitState({"stubborn"}, "running")) << l.output();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the trap is installed
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = l.client("stop stubborn");
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 0) << r.err << l.output();
    const auto s = l.status();
    EXPECT_EQ(s.find("stubborn")->state, "stopped");
    EXPECT_EQ(s.find("stubborn")->last_exit, -9);
    EXPECT_GE(took, 0.9);  // it waited for stop_timeout_s before SIGKILL
    EXPECT_NE(l.output().find("[stubborn] did not stop within 1 s: SIGKILL"), std::string::npos)
        << l.output();
    EXPECT_NE(l.procLog("stubborn").find("SIGKILL"), std::string::npos);
    l.child().signal(SIGTERM);
    EXPECT_EQ(l.child().wait(15.0), 0);
}

TEST(Launcher, LoggerStartsFirstStopsLastAndKeepsEveryMessage) {
    const tt::TempDir tmp("launch_logger");
    const std::string& dir = tmp.str();
    // The publisher exits right after its last message and ends the group: the logger must still
    // get everything (it is stopped last, after a quiet period).
    Launcher l(dir,
               "group: logged\nlogger: {enabled: true, channels: \".*\"}\nprocesses:\n"
               "  - name: pub\n    exec: \"" +
                   tt::bin("stride_test_publisher") +
                   " IMU stride.imu_t 500 600 7\"\n    stop_group_on_exit: true\n"
                   "  - name: other\n    exec: sleep 63\n    depends_on: [pub]\n");
    ASSERT_EQ(l.child().wait(25.0), 0) << l.output();
    const std::string log = l.run() + "/log.lcmlog";
    ASSERT_TRUE(fs::exists(log)) << l.output();
    const auto st = stride::logexport::computeLogStats(log, &schema());
    ASSERT_TRUE(st.channels.count("IMU")) << l.output();
    EXPECT_EQ(st.channels.at("IMU").count, 600) << l.output();
    EXPECT_EQ(st.channels.at("IMU").type, "stride.imu_t");
    EXPECT_FALSE(st.truncated);
    // Every seq once.
    std::set<int64_t> seqs;
    stride::logexport::LogReader rd(log);
    stride::logexport::LogEvent ev;
    while (rd.next(ev)) {
        if (ev.channel != "IMU") continue;
        int64_t seq = 0;
        for (int i = 0; i < 8; ++i) seq = (seq << 8) | ev.data[16 + static_cast<std::size_t>(i)];
        seqs.insert(seq);
    }
    EXPECT_EQ(seqs.size(), 600u);
    EXPECT_EQ(*seqs.rbegin(), 599);
    // CSV export of the lcm-logger log: one row per message, seq in its column.
    std::ostringstream csv;
    const auto res = stride::logexport::exportCsv(log, "IMU", schema(), csv);
    EXPECT_EQ(res.rows, 600);
    EXPECT_EQ(res.columns.at(1), "seq");
    EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
              "log_utime,utime,seq,gyro_rad_s[0],gyro_rad_s[1],gyro_rad_s[2],accel_m_s2[0],"
              "accel_m_s2[1],accel_m_s2[2],temperature_c");
    // GROUP_STATUS went into the log as well, including the final state.
    ASSERT_TRUE(st.channels.count("GROUP_STATUS"));
    EXPECT_EQ(st.channels.at("GROUP_STATUS").type, "stride.group_status_t");
    // Order: logger started before pub, stopped after everything else.
    const std::string out = l.output();
    const auto logger_start = out.find("[lcm-logger] started");
    const auto pub_start = out.find("[pub] started");
    const auto other_start = out.find("[other] started");
    const auto other_stopped = out.find("[other] stopped");
    const auto logger_stop = out.find("[lcm-logger] stopping");
    ASSERT_NE(logger_start, std::string::npos) << out;
    ASSERT_NE(pub_start, std::string::npos) << out;
    ASSERT_NE(other_start, std::string::npos) << out;
    ASSERT_NE(other_stopped, std::string::npos) << out;
    ASSERT_NE(logger_stop, std::string::npos) << out;
    EXPECT_LT(logger_start, pub_start);
    EXPECT_LT(pub_start, other_start);  // depends_on
    EXPECT_LT(other_stopped, logger_stop);
    // Run folder contents.
    EXPECT_TRUE(fs::exists(l.run() + "/group.yaml"));
    EXPECT_NE(l.procLog("pub").find("published 600"), std::string::npos);
    EXPECT_NE(l.procLog("lcm-logger").find("Opening log file"), std::string::npos);
    const auto resolved = YAML::LoadFile(l.run() + "/group.yaml");
    EXPECT_EQ(resolved["processes"][0]["name"].as<std::string>(), "pub");
    EXPECT_EQ(resolved["logger"]["enabled"].as<bool>(), true);
}

TEST(Launcher, ControlCommandsAndDurations) {
    const tt::TempDir tmp("launch_control");
    const std::string& dir = tmp.str();
    Launcher l(dir, R"(group: ctl
processes:
  - name: a
    exec: "sleep 64"
  - name: b
    exec: "sleep 65"
    depends_on: [a]
    start_delay_s: 0.3
  - name: manual
    exec: "sleep 66"
    autostart: false
)",
               {"--duration", "25"});
    ASSERT_TRUE(l.waitState({"a", "b"}, "running")) << l.output();
    auto s = l.status();
    EXPECT_EQ(s.find("manual")->state, "waiting");
    EXPECT_EQ(s.group, "ctl");
    EXPECT_GE(s.find("a")->uptime_s, s.find("b")->uptime_s + 0.2);  // start_delay_s after a

    auto r = l.client("restart a");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    s = l.status();
    EXPECT_EQ(s.find("a")->state, "running");
    EXPECT_EQ(s.find("a")->restarts, 1);
    r = l.client("start manual");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(l.status().find("manual")->state, "running");
    r = l.client("stop all");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    s = l.status();
    for (const auto& n : {"a", "b", "manual"}) EXPECT_EQ(s.find(n)->state, "stopped") << n;
    EXPECT_TRUE(l.child().alive());  // stop all keeps the launcher
    r = l.client("start all");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = l.client("status");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("manual"), std::string::npos);
    r = l.client("stop nope");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("no process 'nope'"), std::string::npos) << r.err;
    const auto reply = sl::controlRequest(l.sock(), "dance");
    EXPECT_EQ(reply.rfind("error: unknown command 'dance'", 0), 0u) << reply;
    r = l.client("shutdown");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(l.child().wait(15.0), 0) << l.output();
    EXPECT_TRUE(leftovers(l.child().pid()).empty());
    EXPECT_FALSE(fs::exists(l.sock()));
}

TEST(Launcher, DurationEndsTheRun) {
    const tt::TempDir tmp("launch_duration");
    const std::string& dir = tmp.str();
    Launcher l(dir, "group: d\nprocesses:\n  - {name: a, exec: sleep 67}\n", {"--duration", "1"});
    EXPECT_EQ(l.child().wait(10.0), 0) << l.output();
    EXPECT_NE(l.output().find("--duration 1 s reached"), std::string::npos) << l.output();
    EXPECT_TRUE(leftovers(l.child().pid()).empty());
}

TEST(Launcher, IsolatedRunsInItsOwnNetworkNamespace) {
    const tt::TempDir tmp("launch_isolated");
    const std::string& dir = tmp.str();
    StatusListener outside;
    Launcher l(dir,
               "group: iso\nlogger: {enabled: true}\nprocesses:\n  - name: pub\n    exec: \"" +
                   tt::bin("stride_test_publisher") + " IMU stride.imu_t 200 100 9 30\"\n",
               {"--isolated"});
    ASSERT_TRUE(l.waitState({"pub", "lcm-logger"}, "running")) << l.output();
    const auto s = l.status();  // the pathname socket reaches into the namespace
    EXPECT_TRUE(s.isolated);
    const std::string mine = fs::read_symlink("/proc/self/ns/net").string();
    const std::string theirs =
        fs::read_symlink("/proc/" + std::to_string(s.launcher_pid) + "/ns/net").string();
    EXPECT_NE(mine, theirs);
    // nsexec joins the group's namespace: the spy sees its traffic there.
    const auto spy = tt::run(tt::bin("stride-launch") + " nsexec --run " + l.run() + " -- " +
                             tt::bin("stride-spy") + " --once -d 1 --json");
    EXPECT_EQ(spy.exit_code, 0) << spy.err;
    EXPECT_NE(spy.out.find("\"channel\": \"IMU\", \"type\": \"stride.imu_t\""), std::string::npos)
        << spy.out;
    ASSERT_TRUE(tt::waitFor(
        [&] { return l.procLog("pub").find("published 100") != std::string::npos; }, 10.0));
    // Traffic stays inside: nothing reached this namespace ...
    EXPECT_TRUE(outside.messages().empty());
    // ... but the group's own logger got it all.
    l.child().signal(SIGINT);
    ASSERT_EQ(l.child().wait(15.0), 0) << l.output();
    const auto st = stride::logexport::computeLogStats(l.run() + "/log.lcmlog", &schema());
    ASSERT_TRUE(st.channels.count("IMU")) << l.output();
    EXPECT_EQ(st.channels.at("IMU").count, 100);
}

// tools/stride as a user types it, with this build's binaries and runs/ in `runs_root`.
tt::Result strideTool(const std::string& args, const std::string& runs_root) {
    return tt::run("STRIDE_BUILD_DIR=" + std::string(STRIDE_BINARY_DIR) + " STRIDE_RUNS_DIR=" +
                   runs_root + " " + STRIDE_SOURCE_DIR + "/tools/stride " + args);
}

std::map<std::string, std::string> runRecord(const std::string& run) {
    std::map<std::string, std::string> kv;
    std::istringstream in(tt::readFile(run + "/launcher.state"));
    for (std::string line; std::getline(in, line);) {
        const auto tab = line.find('\t');
        if (tab != std::string::npos) kv[line.substr(0, tab)] = line.substr(tab + 1);
    }
    return kv;
}

// The run record (launcher.state) joins every live tool to its group: an isolated group in its
// namespace, a group on the host network on the host; without RUN_DIR the newest running group;
// a stopped or killed group is an error, not an empty bus.
TEST(Launcher, LiveToolsJoinTheGroupThroughTheRunRecord) {
    const tt::TempDir tmp("launch_record");
    const std::string& dir = tmp.str();
    const std::string runs = dir + "/runs";
    fs::create_directories(dir + "/iso");
    fs::create_directories(dir + "/host");
    const std::string pub = tt::bin("stride_test_publisher");
    auto iso = std::make_unique<Launcher>(
        dir + "/iso",
        "group: iso\nlogger: {enabled: true}\nprocesses:\n  - {name: pub, exec: \"" + pub +
            " IMU stride.imu_t 200 100000 9 30\"}\n",
        std::vector<std::string>{"--isolated"}, runs + "/iso");
    ASSERT_TRUE(iso->waitState({"pub"}, "running")) << iso->output();
    // Started later: the newest running group.
    auto host = std::make_unique<Launcher>(
        dir + "/host",
        "group: host\nlogger: {enabled: true}\nprocesses:\n  - {name: pub, exec: \"" + pub +
            " WALK_CMD stride.walk_cmd_t 50 100000 9 30\"}\n",
        std::vector<std::string>{"--no-isolated"}, runs + "/host");
    ASSERT_TRUE(host->waitState({"pub"}, "running")) << host->output();

    const auto rec = runRecord(iso->run());
    EXPECT_EQ(rec.at("state"), "running");
    EXPECT_EQ(rec.at("isolated"), "1");
    EXPECT_EQ(rec.at("launcher_pid"), std::to_string(iso->status().launcher_pid));
    const std::string mine = fs::read_symlink("/proc/self/ns/net").string();
    EXPECT_NE(rec.at("net_ns"), mine);
    EXPECT_EQ(runRecord(host->run()).at("isolated"), "0");
    EXPECT_EQ(runRecord(host->run()).at("net_ns"), mine);

    // Named runs: the spy hears each group's own traffic, in the group's namespace.
    auto spy = strideTool("spy " + iso->run() + " --once -d 1 --json", runs);
    EXPECT_EQ(spy.exit_code, 0) << spy.err;
    EXPECT_NE(spy.out.find("\"channel\": \"IMU\""), std::string::npos) << spy.out;
    EXPECT_EQ(spy.out.find("WALK_CMD"), std::string::npos) << spy.out;
    auto ns = strideTool("exec " + iso->run() + " -- readlink /proc/self/ns/net", runs);
    EXPECT_EQ(ns.out, rec.at("net_ns") + "\n") << ns.err;
    spy = strideTool("spy " + host->run() + " --once -d 1 --json", runs);
    EXPECT_EQ(spy.exit_code, 0) << spy.err;
    EXPECT_NE(spy.out.find("\"channel\": \"WALK_CMD\""), std::string::npos) << spy.out;
    ns = strideTool("exec " + host->run() + " -- readlink /proc/self/ns/net", runs);
    EXPECT_EQ(ns.out, mine + "\n") << ns.err;
    // The tool gets the group's URL and run folder.
    const auto env =
        strideTool("exec " + iso->run() + " -- printenv LCM_DEFAULT_URL STRIDE_RUN_DIR", runs);
    EXPECT_EQ(env.out, iso->status().lcm_url + "\n" + iso->run() + "\n") << env.err;

    // No RUN_DIR: the newest running group, then the older one once the newest has stopped.
    const std::string which = "exec -- printenv STRIDE_RUN_DIR";
    EXPECT_EQ(strideTool(which, runs).out, host->run() + "\n");
    ASSERT_EQ(strideTool("stop " + host->run(), runs).exit_code, 0);
    ASSERT_EQ(host->child().wait(15.0), 0) << host->output();
    EXPECT_EQ(runRecord(host->run()).at("state"), "stopped");
    EXPECT_EQ(strideTool(which, runs).out, iso->run() + "\n");

    // A named run that has stopped: a clear error and exit 1, for every live tool.
    for (const std::string tool : {"spy", "teleop", "push", "lcm-spy"}) {
        const auto r = strideTool(tool + " " + host->run() + " --help", runs);
        EXPECT_EQ(r.exit_code, 1) << tool << ": " << r.out;
        EXPECT_NE(r.err.find("run " + host->run() +
                             " (group 'host') is not running: the group "
                             "stopped at "),
                  std::string::npos)
            << tool << ": " << r.err;
    }
    // replay --into: the stopped group's log played into the running one (its logger has it).
    const auto replay = strideTool(
        "replay --into " + iso->run() + " " + host->run() + "/log.lcmlog -e '^WALK_CMD$'", runs);
    EXPECT_EQ(replay.exit_code, 0) << replay.err;
    ASSERT_EQ(strideTool("stop", runs).exit_code, 0);  // the newest running group: iso
    ASSERT_EQ(iso->child().wait(15.0), 0) << iso->output();
    const auto played = stride::logexport::computeLogStats(host->run() + "/log.lcmlog", &schema());
    const auto got = stride::logexport::computeLogStats(iso->run() + "/log.lcmlog", &schema());
    ASSERT_TRUE(played.channels.count("WALK_CMD") && got.channels.count("WALK_CMD")) << replay.err;
    EXPECT_EQ(got.channels.at("WALK_CMD").count, played.channels.at("WALK_CMD").count);
    EXPECT_GT(got.channels.at("IMU").count, 0);

    // A launcher killed without stopping: its record still says running, but the pid is gone.
    fs::create_directories(dir + "/killed");
    Launcher killed(dir + "/killed", "group: k\nprocesses:\n  - {name: a, exec: sleep 71}\n",
                    {"--isolated"}, runs + "/killed");
    ASSERT_TRUE(killed.waitState({"a"}, "running")) << killed.output();
    const int killed_pid = killed.status().launcher_pid;
    kill(killed_pid, SIGKILL);
    killed.child().wait(15.0);
    const auto r = strideTool("spy " + killed.run() + " --once", runs);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("its launcher (pid " + std::to_string(killed_pid)), std::string::npos)
        << r.err;
    // Nothing running at all.
    const auto none = strideTool("spy --once", runs);
    EXPECT_EQ(none.exit_code, 1);
    EXPECT_NE(none.err.find("no running group in " + runs), std::string::npos) << none.err;
    const auto missing = strideTool("teleop " + dir + "/nope --vx 0.1 --duration 1", runs);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("no run folder " + dir + "/nope"), std::string::npos) << missing.err;
}

TEST(Launcher, IsolatesByDefaultWithoutAMulticastRoute) {
    const tt::TempDir tmp("launch_autoiso");
    const std::string& dir = tmp.str();
    // This test's own namespace: remove the route, as on a host without multicast.
    ASSERT_EQ(std::system("ip route del 224.0.0.0/4 dev lo"), 0);
    ASSERT_FALSE(sl::hasMulticastRoute());
    Launcher l(dir, "group: auto\nprocesses:\n  - {name: a, exec: sleep 68}\n");
    ASSERT_TRUE(l.waitState({"a"}, "running")) << l.output();
    EXPECT_TRUE(l.status().isolated);
    EXPECT_NE(l.output().find("no multicast route on this host"), std::string::npos) << l.output();
    l.child().signal(SIGTERM);
    EXPECT_EQ(l.child().wait(15.0), 0) << l.output();
    // --no-isolated refuses nothing here (ttl=0), but LCM itself cannot start without a route.
    Launcher m(dir, "group: host\nprocesses:\n  - {name: a, exec: sleep 69}\n", {"--no-isolated"});
    EXPECT_EQ(m.child().wait(15.0), 1) << m.output();
    EXPECT_NE(m.output().find("cannot open LCM"), std::string::npos) << m.output();
}

TEST(Launcher, StopGroupOnExitPropagatesTheExitCode) {
    const tt::TempDir tmp("launch_exitcode");
    const std::string& dir = tmp.str();
    Launcher l(dir, R"(group: scenario
processes:
  - name: scenario
    exec: "bash -c 'sleep 0.3; exit 3'"
    stop_group_on_exit: true
  - name: helper
    exec: "sleep 70"
)");
    EXPECT_EQ(l.child().wait(15.0), 3) << l.output();
    EXPECT_NE(l.output().find("[scenario] FAILED: exited with code 3"), std::string::npos)
        << l.output();
    EXPECT_TRUE(leftovers(l.child().pid()).empty());
}

TEST(Launcher, SetsTheNicenessOfProcessesAndTheLogger) {
    const tt::TempDir tmp("launch_nice");
    const std::string& dir = tmp.str();
    // Raising the niceness needs no privilege; lowering it (the logger's -5) needs root.
    const bool root = geteuid() == 0;
    const std::string logger_nice = root ? "-5" : "0";
    Launcher l(dir, "group: n\nlogger: {enabled: true, nice: " + logger_nice +
                        "}\nprocesses:\n  - name: a\n    nice: 7\n    exec: \"bash -c 'nice > " +
                        dir + "/a.nice; sleep 0.5'\"\n    stop_group_on_exit: true\n");
    ASSERT_TRUE(tt::waitFor([&] { return !tt::readFile(dir + "/a.nice").empty(); }, 10.0))
        << l.output();
    EXPECT_EQ(tt::readFile(dir + "/a.nice"), "7\n");
    bool seen = false;
    for (const auto& p : sl::scanProcesses()) {
        if (tt::readFile("/proc/" + std::to_string(p.pid) + "/cmdline").rfind("lcm-logger", 0) != 0)
            continue;
        if (tt::readFile("/proc/" + std::to_string(p.pid) + "/environ")
                .find("STRIDE_LAUNCH_ID=" + std::to_string(l.child().pid()) + ":") ==
            std::string::npos)
            continue;
        // Field 19 of /proc/PID/stat is the niceness (fields 3.. follow the ") " of the name).
        const std::string stat = tt::readFile("/proc/" + std::to_string(p.pid) + "/stat");
        std::istringstream fields(stat.substr(stat.rfind(')') + 2));
        std::string f;
        for (int i = 3; i <= 19; ++i) fields >> f;
        EXPECT_EQ(f, logger_nice);
        seen = true;
    }
    EXPECT_TRUE(seen) << "no lcm-logger of this launcher found";
    EXPECT_EQ(l.child().wait(15.0), 0) << l.output();
}

TEST(Launcher, LcmUrlWithTtlIsRefusedOnTheHostNetwork) {
    const tt::TempDir tmp("launch_ttl");
    const std::string& dir = tmp.str();
    Launcher l(dir,
               "group: ttl\nenv: {LCM_DEFAULT_URL: \"udpm://239.255.76.67:7667?ttl=1\"}\n"
               "processes:\n  - {name: a, exec: sleep 71}\n",
               {"--no-isolated"});
    EXPECT_EQ(l.child().wait(10.0), 2);
    EXPECT_NE(l.output().find("has ttl=1: multicast could leave this host"), std::string::npos)
        << l.output();
}
