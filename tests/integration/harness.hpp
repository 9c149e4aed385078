#pragma once
// Simulator-in-the-loop test harness: runs the real process group under the real launcher (and
// lcm-logger) in lockstep, inside the test's private network namespace, and reads the log.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "log_reader.hpp"

namespace stride::testing {

inline std::string sourceDir() {
    return STRIDE_SOURCE_DIR;
}
inline std::string binDir() {
    return std::string(STRIDE_BINARY_DIR) + "/bin";
}
// Where every integration test writes its runs, configs and tables: <build>/test-runs.
inline std::string runDir() {
    return std::string(STRIDE_BINARY_DIR) + "/test-runs";
}

struct GroupRun {
    std::string dir;
    int exit_code = -1;
    std::string logPath() const { return dir + "/log.lcmlog"; }
    std::string launcherLog() const { return dir + "/launcher.out"; }
};

// Exit status of a shell command (127 etc. as the shell reports).
inline int shell(const std::string& cmd) {
    const int r = std::system(cmd.c_str());
    if (r == -1) return -1;
    return WIFEXITED(r) ? WEXITSTATUS(r) : 128 + WTERMSIG(r);
}

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::string launchCommand(const GroupRun& run, const std::string& scenario,
                                 const std::vector<std::string>& sets, const std::string& group) {
    std::string scen = scenario;
    if (scen.find('/') == std::string::npos)
        scen = sourceDir() + "/config/scenarios/" + scen + ".yaml";
    std::string cmd = binDir() + "/stride-launch run " + sourceDir() + "/config/groups/" + group +
                      ".yaml --out " + run.dir + " --set SCENARIO=" + scen;
    for (const auto& s : sets) cmd += " --set '" + s + "'";
    return cmd;
}

inline GroupRun prepareRun(const std::string& name) {
    GroupRun run;
    run.dir = runDir() + "/" + name;
    std::filesystem::remove_all(run.dir);
    std::filesystem::create_directories(run.dir);
    return run;
}

// The first line of a during-script: wait (at most 10 s) until the launcher's run record says
// the group is running, so that `stride-launch nsexec --run $RUN` can join it.
inline std::string waitUntilRunning() {
    return "for i in $(seq 100); do grep -q '^state[[:space:]]running' $RUN/launcher.state "
           "2>/dev/null && break; sleep 0.1; done; ";
}

// Starts the group in the background and runs `during` (a shell snippet; $RUN is the run folder,
// $BIN the binaries) while it runs; returns when the group has ended.
inline GroupRun runGroupWhile(const std::string& name, const std::string& scenario,
                              const std::string& during, const std::vector<std::string>& sets = {},
                              const std::string& group = "sim") {
    GroupRun run = prepareRun(name);
    const std::string script_path = run.dir + "/during.sh";
    {
        std::ofstream script(script_path);
        script << "RUN=" << run.dir << "\nBIN=" << binDir() << "\n"
               << launchCommand(run, scenario, sets, group) << " > " << run.launcherLog()
               << " 2>&1 &\n"
               << "L=$!\n( " << during << " ) > " << run.dir << "/during.out 2>&1\nwait $L\n";
    }
    run.exit_code = shell("bash " + script_path);
    return run;
}

// The same run on the fast lockstep runner (stride-fast: the group hosted in one OS process,
// byte-identical payloads, no network): the command of launchCommand with stride-fast.
inline std::string fastCommand(const GroupRun& run, const std::string& scenario,
                               const std::vector<std::string>& sets, const std::string& group) {
    std::string cmd = launchCommand(run, scenario, sets, group);
    const std::string launch = binDir() + "/stride-launch run ";
    cmd.replace(cmd.find(launch), launch.size(), binDir() + "/stride-fast ");
    return cmd;
}

// STRIDE_RUNNER=fast: runGroup (not runGroupWhile, whose live tools need the network) runs on
// stride-fast, for long by-hand tables and sweeps that do not test the transport, e.g.
//   STRIDE_RUNNER=fast STRIDE_S8_TABLE=1 build/bin/integration_test_push_recovery
inline bool fastRunnerRequested() {
    const char* r = std::getenv("STRIDE_RUNNER");
    return r != nullptr && std::string(r) == "fast";
}

// Runs config/groups/<group>.yaml with the given scenario (a file under config/scenarios or a
// path) into <build>/test-runs/<name>, in the foreground, until the scenario ends.
inline GroupRun runGroup(const std::string& name, const std::string& scenario,
                         const std::vector<std::string>& sets = {},
                         const std::string& group = "sim") {
    GroupRun run = prepareRun(name);
    const std::string cmd = fastRunnerRequested() ? fastCommand(run, scenario, sets, group)
                                                  : launchCommand(run, scenario, sets, group);
    run.exit_code = shell(cmd + " > " + run.launcherLog() + " 2>&1");
    return run;
}

// Always on stride-fast (tests of the fast runner itself).
inline GroupRun runFast(const std::string& name, const std::string& scenario,
                        const std::vector<std::string>& sets = {},
                        const std::string& group = "sim") {
    GroupRun run = prepareRun(name);
    run.exit_code =
        shell(fastCommand(run, scenario, sets, group) + " > " + run.launcherLog() + " 2>&1");
    return run;
}

// STRIDE_TEST_SET="a.b.c=yaml;d.e=yaml", for experiments, adds overrides after the own of every
// test that writes its configuration with writeConfig (below): the test then runs another system
// than the one its name and assertions describe. Refused when CI is set (CI=true, as CI services
// set it: the test fails); otherwise announced on stderr in every test whose configuration it
// changes and recorded as that test's STRIDE_TEST_SET property (in the gtest XML report).
using ConfigOverrides = std::vector<std::pair<std::string, std::string>>;
inline ConfigOverrides experimentOverrides(const std::string& config_name) {
    const char* extra = std::getenv("STRIDE_TEST_SET");
    if (extra == nullptr || *extra == '\0') return {};
    const char* ci = std::getenv("CI");
    if (ci != nullptr && *ci != '\0' && std::string(ci) != "false" && std::string(ci) != "0")
        throw std::runtime_error(std::string("STRIDE_TEST_SET='") + extra + "' with CI=" + ci +
                                 ": refused (it rewrites the configuration the test checks)");
    ConfigOverrides out;
    std::stringstream es(extra);
    for (std::string item; std::getline(es, item, ';');) {
        const auto eq = item.find('=');
        if (item.empty()) continue;
        if (eq == std::string::npos)
            throw std::runtime_error("STRIDE_TEST_SET: '" + item + "' is not KEY=VALUE");
        out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test =
        info ? std::string(info->test_suite_name()) + "." + info->name() : "(no test)";
    std::fprintf(stderr,
                 "\n**** STRIDE_TEST_SET='%s' changes the configuration of %s (%s): its result is "
                 "NOT the shipped system's ****\n\n",
                 extra, test.c_str(), config_name.c_str());
    std::fflush(stderr);
    if (info) ::testing::Test::RecordProperty("STRIDE_TEST_SET", extra);
    return out;
}

// config/processes.yaml with some keys set, written to <build>/test-runs/<name>.processes.yaml;
// returns the path (for --set CONFIG=...). Each override is a dotted key path and a YAML value,
// e.g. {"walking_control.feedback.timing.enabled", "false"} or {"...gains", "{p_sag: 1}"}. Every
// section of the path but the last key must exist (a misspelt path fails instead of being
// ignored by the test and then rejected by the process). STRIDE_TEST_SET's overrides (above)
// come after the test's own.
inline std::string writeConfig(const std::string& name, const ConfigOverrides& test_overrides) {
    YAML::Node root = YAML::LoadFile(sourceDir() + "/config/processes.yaml");
    ConfigOverrides overrides = test_overrides;
    for (auto& o : experimentOverrides(name)) overrides.push_back(std::move(o));
    for (const auto& [path, value] : overrides) {
        std::vector<std::string> keys;
        std::stringstream ss(path);
        for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
        // yaml-cpp's operator[] on a non-const node returns a handle into the tree; walk by
        // reassigning handles (a Node copy shares the same underlying node).
        std::vector<YAML::Node> chain{root};
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            YAML::Node next = chain.back()[keys[i]];
            if (!next.IsMap())
                throw std::runtime_error("writeConfig: processes.yaml has no section '" + keys[i] +
                                         "' on the path " + path);
            chain.push_back(next);
        }
        chain.back()[keys.back()] = YAML::Load(value);
    }
    const std::string dir = runDir();
    std::filesystem::create_directories(dir);
    const std::string out = dir + "/" + name + ".processes.yaml";
    std::ofstream(out) << YAML::Dump(root) << "\n";
    return out;
}

// Push-impulse table: for each horizontal direction (forward, backward, left, right) the largest
// push impulse (N s) that `survives(on, dir_x, dir_y, impulse_ns)` survives with the mechanism
// under test on and off, by bisection on [0, 8] N s (8 N s knocks the 6.4 kg robot over either
// way) to 0.125 N s. Environment variable `dirs_env`, if set, picks directions by name. The table
// (with the on/off ratios) is printed and written to <build>/test-runs/<file_name>. The tables'
// headline claim is asserted: the mechanism never lowers the largest survivable push (on >= off
// in every direction run, to the bisection's resolution) and raises it in one at least.
inline void pushImpulseTable(const std::string& title, const std::string& mechanism,
                             const char* dirs_env, const std::string& file_name,
                             const std::function<bool(bool, double, double, double)>& survives) {
    struct Dir {
        const char* name;
        double x, y;
    };
    const Dir dirs[] = {{"forward", 1, 0}, {"backward", -1, 0}, {"left", 0, 1}, {"right", 0, -1}};
    std::ostringstream table;
    char head[160];
    std::snprintf(head, sizeof head, "%-10s  %-14s  %-9s  on/off\n", "direction",
                  (mechanism + " on").c_str(), "off");
    table << title << " (bisection to 0.125 N s)\n" << head;
    const char* only = std::getenv(dirs_env);
    double sum_on = 0.0, sum_off = 0.0;
    for (const auto& d : dirs) {
        if (only && std::string(only).find(d.name) == std::string::npos) continue;
        double best[2] = {0, 0};
        for (int on = 1; on >= 0; --on) {
            double lo = 0.0, hi = 8.0;
            while (hi - lo > 0.125) {
                const double mid = 0.5 * (lo + hi);
                (survives(on == 1, d.x, d.y, mid) ? lo : hi) = mid;
            }
            best[on] = lo;
        }
        char row[160];
        std::snprintf(row, sizeof row, "%-10s  %6.2f N s      %6.2f N s  %5.2f\n", d.name, best[1],
                      best[0], best[0] > 0 ? best[1] / best[0] : 0.0);
        table << row;
        std::printf("%s", row);
        std::fflush(stdout);
        EXPECT_GE(best[1], best[0])
            << title << ": " << mechanism << " on survives less (" << d.name << ")";
        sum_on += best[1];
        sum_off += best[0];
    }
    EXPECT_GT(sum_on, sum_off) << title << ": " << mechanism << " raises no direction's push";
    std::printf("\n%s", table.str().c_str());
    const std::string dir = runDir();
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/" + file_name) << table.str();
}

// Runs tools/plot/stride-plot.sh on a run folder and checks that each named plot was drawn
// (a PNG of more than 10 kB in RUN/plots). Skips the test when gnuplot is not installed; call
// it last in a test.
inline void drawAndCheckPlots(const std::string& run_dir,
                              std::initializer_list<const char*> plots) {
    if (shell("command -v gnuplot > /dev/null") != 0) GTEST_SKIP() << "gnuplot is not installed";
    const std::string out = run_dir + "/plot.out";
    ASSERT_EQ(shell("STRIDE_BIN=" + binDir() + " " + sourceDir() + "/tools/plot/stride-plot.sh " +
                    run_dir + " > " + out + " 2>&1"),
              0)
        << readFile(out);
    for (const std::string plot : plots) {
        const std::string png = run_dir + "/plots/" + plot + ".png";
        ASSERT_TRUE(std::filesystem::exists(png)) << png << "\n" << readFile(out);
        EXPECT_GT(std::filesystem::file_size(png), 10000u) << png << " looks empty";
        std::printf("plot: %s (%ju bytes)\n", png.c_str(),
                    static_cast<std::uintmax_t>(std::filesystem::file_size(png)));
    }
}

}  // namespace stride::testing
