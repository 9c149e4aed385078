// Group files of stride-launch: schema, ${VAR} expansion, --set overrides, start order, and errors
// that name the file, line, key and reason (no processes started).
#include <gtest/gtest.h>

#include <csignal>

#include "stride/launcher/group_config.hpp"
#include "stride/launcher/netns.hpp"
#include "stride/launcher/run_record.hpp"
#include "subprocess.hpp"

namespace sl = stride::launcher;
namespace tt = stride::tools_test;

namespace {

const std::map<std::string, std::string> kBuiltins = {{"BIN", "/opt/stride/bin"},
                                                      {"RUNDIR", "/tmp/run"}};

sl::GroupConfig parse(const std::string& y, const std::vector<std::string>& sets = {}) {
    return sl::parseGroupConfig(y, "g.yaml", kBuiltins, sets);
}

std::string error(const std::string& y, const std::vector<std::string>& sets = {}) {
    try {
        parse(y, sets);
    } catch (const sl::GroupConfigError& e) {
        return e.what();
    }
    return "(no error)";
}

const char* kGroup = R"(group: sim
vars: {CONFIG: "${ROBOT:-kid}.yaml", ROBOT_DIR: "/robots/${ROBOT:-kid}"}
env: {LCM_DEFAULT_URL: "udpm://239.255.76.67:7667?ttl=0", X: "${BIN}/x"}
logger: {enabled: true, channels: "^(IMU|EST_STATE)$", nice: -5, realtime_priority: 5}
processes:
  - name: walking_control
    nice: 3
    realtime_priority: 40
    exec: "${BIN}/walking_control --config ${CONFIG} --cost $$5"
    respawn: true
    depends_on: [estimator, sim]
  - name: sim
    exec: "${BIN}/stride-sim --robot ${ROBOT_DIR}"
    stop_signal: SIGTERM
    stop_timeout_s: 3
  - name: estimator
    exec: "${BIN}/state_estimator"
    depends_on: sim
    start_delay_s: 0.5
    env: {GAIN: "2"}
)";

}  // namespace

TEST(LauncherConfig, ParsesExpandsAndOrders) {
    const sl::GroupConfig g = parse(kGroup);
    EXPECT_EQ(g.group, "sim");
    ASSERT_EQ(g.processes.size(), 3u);
    // Dependencies first, file order otherwise.
    EXPECT_EQ(g.processes[0].name, "sim");
    EXPECT_EQ(g.processes[1].name, "estimator");
    EXPECT_EQ(g.processes[2].name, "walking_control");
    const auto* wc = g.find("walking_control");
    ASSERT_NE(wc, nullptr);
    EXPECT_EQ(wc->exec, "/opt/stride/bin/walking_control --config kid.yaml --cost $5");
    EXPECT_TRUE(wc->respawn);
    EXPECT_EQ(wc->stop_signal, SIGINT);
    EXPECT_DOUBLE_EQ(wc->stop_timeout_s, 3.0);
    EXPECT_EQ(g.find("sim")->stop_signal, SIGTERM);
    EXPECT_EQ(g.find("sim")->exec, "/opt/stride/bin/stride-sim --robot /robots/kid");
    EXPECT_EQ(g.find("estimator")->depends_on, std::vector<std::string>{"sim"});
    EXPECT_DOUBLE_EQ(g.find("estimator")->start_delay_s, 0.5);
    EXPECT_EQ(g.find("estimator")->env.at("GAIN"), "2");
    EXPECT_EQ(g.env.at("X"), "/opt/stride/bin/x");
    EXPECT_TRUE(g.logger.enabled);
    EXPECT_EQ(g.logger.channels, "^(IMU|EST_STATE)$");
    EXPECT_EQ(g.logger.nice, -5);
    EXPECT_EQ(g.logger.realtime_priority, 5);
    EXPECT_EQ(wc->nice, 3);
    EXPECT_EQ(wc->realtime_priority, 40);
    EXPECT_EQ(g.find("sim")->realtime_priority, 0);
    EXPECT_EQ(g.find("sim")->nice, 0);
    EXPECT_EQ(g.vars.at("CONFIG"), "kid.yaml");
}

TEST(LauncherConfig, SetOverridesVariablesAndValues) {
    const sl::GroupConfig g =
        parse(kGroup, {"ROBOT=adult", "logger.enabled=false", "processes.sim.respawn=true",
                       "processes.estimator.env.GAIN=7", "env.Y=1"});
    EXPECT_EQ(g.find("walking_control")->exec,
              "/opt/stride/bin/walking_control --config adult.yaml --cost $5");
    EXPECT_FALSE(g.logger.enabled);
    EXPECT_TRUE(g.find("sim")->respawn);
    EXPECT_EQ(g.find("estimator")->env.at("GAIN"), "7");
    EXPECT_EQ(g.env.at("Y"), "1");
    EXPECT_EQ(g.vars.at("ROBOT"), "adult");
    EXPECT_NE(error(kGroup, {"processes.nope.respawn=true"}).find("no process named 'nope'"),
              std::string::npos);
    EXPECT_NE(error(kGroup, {"novalue"}).find("expected KEY=VALUE"), std::string::npos);
    EXPECT_NE(error(kGroup, {"logger.colour=red"}).find("logger.colour: unknown key"),
              std::string::npos);
}

TEST(LauncherConfig, ResolvedDumpLoadsToTheSameGroup) {
    const sl::GroupConfig g = parse(kGroup, {"ROBOT=adult"});
    const std::string dump = sl::dumpGroupConfig(g);
    const sl::GroupConfig h = sl::parseGroupConfig(dump, "group.yaml", {}, {});
    ASSERT_EQ(h.processes.size(), g.processes.size());
    for (std::size_t i = 0; i < g.processes.size(); ++i) {
        EXPECT_EQ(h.processes[i].name, g.processes[i].name);
        EXPECT_EQ(h.processes[i].exec, g.processes[i].exec);
        EXPECT_EQ(h.processes[i].stop_signal, g.processes[i].stop_signal);
        EXPECT_EQ(h.processes[i].depends_on, g.processes[i].depends_on);
        EXPECT_EQ(h.processes[i].env, g.processes[i].env);
        EXPECT_EQ(h.processes[i].nice, g.processes[i].nice);
        EXPECT_EQ(h.processes[i].realtime_priority, g.processes[i].realtime_priority);
    }
    EXPECT_EQ(h.logger.nice, g.logger.nice);
    EXPECT_EQ(h.logger.realtime_priority, g.logger.realtime_priority);
    EXPECT_EQ(h.env, g.env);
    EXPECT_EQ(h.logger.channels, g.logger.channels);
    EXPECT_EQ(dump.find("${"), std::string::npos) << dump;
}

TEST(LauncherConfig, ErrorsNameFileLineKeyAndReason) {
    struct Case {
        std::string yaml, expected;
    };
    const std::vector<Case> cases = {
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n    respwan: true\n",
         "g.yaml:5: processes[0] (a).respwan: unknown key"},
        {"group: g\nprocesses:\n  - name: a\n",
         "g.yaml:3: processes[0] (a).exec: missing required key"},
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n    respawn: maybe\n",
         "g.yaml:5: processes[0] (a).respawn: 'maybe' is not a boolean"},
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n    stop_signal: SIGFOO\n",
         "g.yaml:5: processes[0] (a).stop_signal: unknown signal 'SIGFOO'"},
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n    stop_timeout_s: -1\n",
         "processes[0] (a).stop_timeout_s: value -1 out of range"},
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n  - name: a\n    exec: y\n",
         "g.yaml:5: processes[1] (a).name: duplicate process name (first at line 3)"},
        {"group: g\nprocesses:\n  - name: a\n    exec: x\n    depends_on: [b]\n",
         "g.yaml:5: processes.a.depends_on: unknown process 'b'"},
        {"group: g\nprocesses:\n  - {name: a, exec: x, depends_on: [b]}\n  - {name: b, exec: y, "
         "depends_on: [a]}\n",
         "dependency cycle among: a, b"},
        {"group: g\nprocesses:\n  - name: a\n    exec: \"${NOPE}/x\"\n",
         "g.yaml:4: processes[0] (a).exec: undefined variable ${NOPE}"},
        {"group: g\nprocesses:\n  - name: a\n    exec: [x\n", "g.yaml:5: YAML syntax error"},
        {"processes:\n  - {name: a, exec: x}\n", "g.yaml:1: group: missing required key"},
        {"group: g\nprocesses: []\n", "processes: the group has no process"},
        {"group: g\nprocesses:\n  - {name: lcm-logger, exec: x}\n", "reserved for the logger"},
        {"group: g\nlogger: {channels: \"(\"}\nprocesses:\n  - {name: a, exec: x}\n",
         "g.yaml:2: logger.channels: '(' is not a valid regular expression"},
        {"group: g\nvars: {A: \"${B}\", B: \"${A}\"}\nprocesses:\n  - {name: a, exec: \"${A}\"}\n",
         "refers to itself"},
        {"group: 'bad name'\nprocesses:\n  - {name: a, exec: x}\n",
         "group: 'bad name' is not a valid name"},
        {"group: g\nprocesses:\n  - {name: a, exec: x, nice: 20}\n",
         "g.yaml:3: processes[0] (a).nice: value 20 out of range [-20, 19]"},
        {"group: g\nlogger: {nice: 1.5}\nprocesses:\n  - {name: a, exec: x}\n",
         "g.yaml:2: logger.nice: niceness must be a whole number"},
        {"group: g\nlogger: {realtime_priority: 100}\nprocesses:\n  - {name: a, exec: x}\n",
         "g.yaml:2: logger.realtime_priority: value 100 out of range [0, 99]"},
        {"group: g\nprocesses:\n  - {name: a, exec: x, realtime_priority: 2.5}\n",
         "g.yaml:3: processes[0] (a).realtime_priority: SCHED_FIFO priority must be a whole"},
        {"group: g\nprocesses:\n  - {name: a, exec: x}\nextra: 1\n",
         "g.yaml:4: extra: unknown key"},
    };
    for (const auto& c : cases) {
        const std::string e = error(c.yaml);
        EXPECT_NE(e.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "\ngot: " << e;
    }
}

TEST(LauncherConfig, EssentialProcessesAreNotRespawned) {
    const auto g =
        parse("group: g\nprocesses:\n  - name: sim\n    exec: sleep 1\n    essential: true\n");
    EXPECT_TRUE(g.processes.at(0).essential);
    EXPECT_FALSE(g.processes.at(0).respawn);
    EXPECT_NE(sl::dumpGroupConfig(g).find("essential: true"), std::string::npos);
    EXPECT_NE(
        error("group: g\nprocesses:\n  - name: sim\n    exec: sleep 1\n    respawn: true\n"
              "    essential: true\n")
            .find("g.yaml:6: processes[0] (sim).essential: an essential process is not respawned"),
        std::string::npos);
    // The simulator of the shipped groups is essential.
    for (const char* group : {"sim", "sim-realtime"}) {
        const auto r = tt::run(tt::bin("stride-launch") + " check " + STRIDE_SOURCE_DIR +
                               "/config/groups/" + group + ".yaml");
        EXPECT_EQ(r.exit_code, 0) << r.err;
        const auto sim = r.out.find("name: sim\n");
        ASSERT_NE(sim, std::string::npos) << r.out;
        EXPECT_NE(r.out.find("essential: true", sim), std::string::npos) << r.out;
        EXPECT_LT(r.out.find("essential: true", sim), r.out.find("name: servo_driver")) << r.out;
    }
}

TEST(LauncherConfig, ExampleGroupIsValid) {
    const auto r = tt::run(tt::bin("stride-launch") + " check " + STRIDE_SOURCE_DIR +
                           "/tools/launcher/examples/dummy.yaml --set PERIOD=0.1");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("sleep 0.1"), std::string::npos) << r.out;
}

TEST(LauncherConfig, Signals) {
    EXPECT_EQ(sl::parseSignal("SIGTERM"), SIGTERM);
    EXPECT_EQ(sl::parseSignal("term"), SIGTERM);
    EXPECT_EQ(sl::parseSignal("9"), 9);
    EXPECT_EQ(sl::parseSignal("SIGNOPE"), -1);
    EXPECT_EQ(sl::signalName(SIGKILL), "SIGKILL");
}

TEST(LauncherConfig, LocalOnlyUrls) {
    EXPECT_EQ(sl::checkLocalOnlyUrl("udpm://239.255.76.67:7667?ttl=0"), "");
    EXPECT_EQ(sl::checkLocalOnlyUrl("udpm://239.255.76.67:7667"), "");
    EXPECT_EQ(sl::checkLocalOnlyUrl("memq://"), "");
    EXPECT_NE(sl::checkLocalOnlyUrl("udpm://239.255.76.67:7667?ttl=1").find("ttl=1"),
              std::string::npos);
}

TEST(LauncherConfig, CommandLineRejectsBadGroupFiles) {
    const tt::TempDir tmp("launcher_cli");
    const std::string& dir = tmp.str();
    const std::string exe = tt::bin("stride-launch");
    {
        std::ofstream f(dir + "/bad.yaml");
        f << "group: g\nprocesses:\n  - name: a\n    exec: sleep 1\n    respawn: perhaps\n";
    }
    auto r = tt::run(exe + " run " + dir + "/bad.yaml --out " + dir + "/run");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(dir + "/bad.yaml:5: processes[0] (a).respawn: 'perhaps' is not a boolean"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << "nothing may be created for a bad file";
    {
        std::ofstream f(dir + "/noprog.yaml");
        f << "group: g\nprocesses:\n  - name: a\n    exec: /no/such/program --x\n";
    }
    r = tt::run(exe + " run " + dir + "/noprog.yaml --out " + dir + "/run");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("processes.a.exec: program '/no/such/program' not found"),
              std::string::npos)
        << r.err;
    r = tt::run(exe + " run " + dir + "/missing.yaml");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("missing.yaml: cannot open group file"), std::string::npos) << r.err;
    {
        std::ofstream f(dir + "/good.yaml");
        f << "group: g\nprocesses:\n  - name: a\n    exec: sleep ${T}\n";
    }
    r = tt::run(exe + " check " + dir + "/good.yaml --set T=3");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("exec: \"sleep 3\""), std::string::npos) << r.out;
    r = tt::run(exe + " status --run " + dir + "/nothing");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("no run folder " + dir + "/nothing"), std::string::npos) << r.err;
}

// The run record: written and read back; a reused pid (other start time), a missing or malformed
// record, and a stopped run are told apart, each with a message for the user.
TEST(RunRecord, RoundTripAndEveryWayOfNotRunning) {
    namespace fs = std::filesystem;
    const tt::TempDir tmp("run_record");
    const fs::path run = tmp.str();
    sl::RunRecord r = sl::recordForThisProcess("g", true, "udpm://239.255.76.67:7667?ttl=0");
    EXPECT_EQ(r.launcher_pid, getpid());
    EXPECT_GT(r.launcher_start_ticks, 0u);
    EXPECT_EQ(r.net_ns, fs::read_symlink("/proc/self/ns/net").string());
    sl::writeRunRecord(run, r);
    sl::RunRecord back;
    std::string why;
    ASSERT_TRUE(sl::readRunRecord(run, &back, &why)) << why;
    EXPECT_EQ(back.group, "g");
    EXPECT_TRUE(back.isolated);
    EXPECT_EQ(back.lcm_url, r.lcm_url);
    EXPECT_EQ(back.launcher_start_ticks, r.launcher_start_ticks);
    EXPECT_EQ(sl::notRunningReason(run, back), "");  // this process is "the launcher"
    fs::path found;
    ASSERT_TRUE(sl::findRunningGroup(run, "/nonexistent", &found, &back, &why)) << why;
    EXPECT_EQ(found, run);

    back.launcher_start_ticks += 1;  // the same pid, another process
    EXPECT_NE(sl::notRunningReason(run, back).find("is gone without stopping the group"),
              std::string::npos);
    sl::markStopped(&r, 3);
    sl::writeRunRecord(run, r);
    EXPECT_FALSE(sl::findRunningGroup(run, "", &found, &back, &why));
    EXPECT_NE(why.find("is not running: the group stopped at "), std::string::npos) << why;
    EXPECT_NE(why.find("(exit code 3)"), std::string::npos) << why;

    std::ofstream(run / sl::kRunRecordFile) << "state\trunning\nlauncher_pid\tpid-of-mine\n";
    EXPECT_FALSE(sl::readRunRecord(run, &back, &why));
    EXPECT_NE(why.find("bad value of launcher_pid"), std::string::npos) << why;
    std::ofstream(run / sl::kRunRecordFile) << "garbage";
    EXPECT_FALSE(sl::readRunRecord(run, &back, &why));
    EXPECT_NE(why.find("incomplete record"), std::string::npos) << why;
    fs::remove(run / sl::kRunRecordFile);
    EXPECT_FALSE(sl::readRunRecord(run, &back, &why));
    EXPECT_NE(why.find("not a stride-launch run"), std::string::npos) << why;
    EXPECT_FALSE(sl::readRunRecord(run / "nope", &back, &why));
    EXPECT_NE(why.find("no run folder"), std::string::npos) << why;
    EXPECT_EQ(sl::processStartTicks(0), 0u);
    EXPECT_EQ(sl::processStartTicks(-5), 0u);
}
