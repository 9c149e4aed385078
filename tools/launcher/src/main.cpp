// stride-launch: procman-like launcher of Stride process groups (see tools/launcher/README.md).
//   stride-launch run GROUP.yaml [--out RUNDIR] [--isolated|--no-isolated] [--duration S]
//                                [--set KEY=VALUE]...
//   stride-launch check GROUP.yaml [--set KEY=VALUE]...      validate, print the resolved group
//   stride-launch status|start|stop|restart|shutdown [NAME|all] [--run RUNDIR]
//   stride-launch nsexec [--run RUNDIR] -- CMD...            run CMD as a member of the running
//                                                            group (namespace, LCM URL)
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "stride/launcher/control.hpp"
#include "stride/launcher/group_config.hpp"
#include "stride/launcher/netns.hpp"
#include "stride/launcher/run_record.hpp"
#include "stride/launcher/supervisor.hpp"

#ifndef STRIDE_LAUNCH_SOURCE_DIR
#define STRIDE_LAUNCH_SOURCE_DIR ""
#endif

namespace fs = std::filesystem;
using namespace stride::launcher;

namespace {

constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

std::string selfDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

fs::path runsRoot() {
    if (const char* r = std::getenv("STRIDE_RUNS_DIR"); r != nullptr && *r != '\0') return r;
    return fs::current_path() / "runs";
}

fs::path newRunDir() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
    fs::path base = runsRoot() / buf;
    fs::path p = base;
    for (int i = 2; fs::exists(p); ++i) p = base.string() + "-" + std::to_string(i);
    return p;
}

// The run a client command talks to: --run, else env STRIDE_RUN_DIR, else the newest running
// group under runs/. Throws std::runtime_error (for the user) when that run is not running.
fs::path clientRunDir(const std::string& flag, RunRecord* record = nullptr) {
    fs::path given = flag;
    if (const char* r = std::getenv("STRIDE_RUN_DIR"); given.empty() && r != nullptr && *r != '\0')
        given = r;
    fs::path found;
    RunRecord rec;
    std::string why;
    if (!findRunningGroup(given, runsRoot(), &found, &rec, &why)) throw std::runtime_error(why);
    if (record != nullptr) *record = rec;
    return found;
}

bool isShellWord(const std::string& w) {
    static const std::set<std::string> kw = {
        "exec",   "cd", "if",   "while", "for",    "until", "case", "{",    "(",    "!",     "[[",
        "source", ".",  "eval", "env",   "export", "trap",  "set",  "time", "nice", "ulimit"};
    return kw.count(w) > 0 || w.find_first_of("$`'\"\\;&|<>(){}*?~") != std::string::npos;
}

// The program of an exec line must exist before anything starts (checks the first word only;
// shell constructs are left to bash).
std::string checkProgram(const ProcessConfig& p) {
    std::istringstream in(p.exec);
    std::string w;
    while (in >> w) {
        const auto eq = w.find('=');
        if (eq != std::string::npos && eq > 0 && w.find('/') > eq) continue;  // NAME=VALUE prefix
        break;
    }
    if (w.empty() || isShellWord(w)) return "";
    if (w.find('/') != std::string::npos) {
        if (access(w.c_str(), X_OK) == 0 && !fs::is_directory(w)) return "";
        return "program '" + w + "' " + (fs::exists(w) ? "is not executable" : "not found") +
               " (exec: " + p.exec + ")";
    }
    const char* path = std::getenv("PATH");
    std::stringstream ps(path ? path : "/usr/bin:/bin");
    for (std::string d; std::getline(ps, d, ':');)
        if (!d.empty() && access((fs::path(d) / w).c_str(), X_OK) == 0) return "";
    if (w == "true" || w == "false" || w == "echo" || w == "test" || w == "kill" || w == "sleep" ||
        w == "wait" || w == "read" || w == "printf")
        return "";
    return "program '" + w + "' not found in PATH (exec: " + p.exec + ")";
}

GroupConfig loadChecked(const std::string& file, const fs::path& run_dir,
                        const std::vector<std::string>& sets) {
    GroupConfig cfg = loadGroupConfig(
        file, builtinVars(file, run_dir.string(), selfDir(), STRIDE_LAUNCH_SOURCE_DIR), sets);
    for (const auto& p : cfg.processes) {
        const std::string problem = checkProgram(p);
        if (!problem.empty())
            throw GroupConfigError(file + ": processes." + p.name + ".exec: " + problem);
    }
    return cfg;
}

int cmdRun(const std::string& file, std::string out, bool isolated, bool no_isolated,
           double duration, const std::vector<std::string>& sets, const std::string& logger_prog) {
    const fs::path run_dir = out.empty() ? newRunDir() : fs::absolute(out);
    GroupConfig cfg;
    try {
        cfg = loadChecked(file, run_dir, sets);
    } catch (const GroupConfigError& e) {
        std::cerr << "stride-launch: bad group file: " << e.what() << "\n";
        return 2;
    }
    std::string url = kDefaultLcmUrl;
    if (const char* e = std::getenv("LCM_DEFAULT_URL"); e != nullptr && *e != '\0') url = e;
    if (auto it = cfg.env.find("LCM_DEFAULT_URL"); it != cfg.env.end()) url = it->second;

    bool isolate = isolated;
    if (!isolated && !no_isolated && !hasMulticastRoute()) {
        isolate = true;
        std::cerr << "stride-launch: no multicast route on this host: running the group in a "
                     "private network namespace (--no-isolated to override)\n";
    }
    if (isolate) {
        try {
            enterPrivateNetworkNamespace();
        } catch (const std::exception& e) {
            std::cerr << "stride-launch: --isolated: " << e.what() << "\n";
            return 1;
        }
    } else if (const std::string problem = checkLocalOnlyUrl(url); !problem.empty()) {
        std::cerr << "stride-launch: " << problem << "\n";
        return 2;
    }

    RunRecord record;
    bool recorded = false;
    int exit_code = 1;
    try {
        fs::create_directories(run_dir / "logs");
        {
            std::ofstream g(run_dir / "group.yaml");
            g << dumpGroupConfig(cfg);
        }
        {
            std::ofstream p(run_dir / "launcher.pid");
            p << getpid() << "\n";
        }
        record = recordForThisProcess(cfg.group, isolate, url);
        writeRunRecord(run_dir, record);  // how the tools reach the group (run_record.hpp)
        recorded = true;
        if (out.empty()) {
            const fs::path latest = runsRoot() / "latest";
            std::error_code ec;
            fs::remove(latest, ec);
            fs::create_directory_symlink(run_dir.filename(), latest, ec);
        }
        SupervisorOptions opt;
        opt.run_dir = run_dir.string();
        opt.lcm_url = url;
        opt.duration_s = duration;
        opt.isolated = isolate;
        if (!logger_prog.empty()) opt.logger_program = logger_prog;
        Supervisor sup(cfg, opt);
        exit_code = sup.run();
    } catch (const std::exception& e) {
        std::cerr << "stride-launch: " << e.what() << "\n";
        exit_code = 1;
    }
    if (recorded) {
        markStopped(&record, exit_code);
        try {
            writeRunRecord(run_dir, record);
        } catch (const std::exception& e) {
            std::cerr << "stride-launch: " << e.what() << "\n";
        }
    }
    return exit_code;
}

void printStatus(const StatusReply& s) {
    std::printf("group %s  run %s  launcher pid %d%s%s\n", s.group.c_str(), s.run_dir.c_str(),
                s.launcher_pid, s.isolated ? "  (private network namespace)" : "",
                s.shutting_down ? "  STOPPING" : "");
    std::printf("%-22s %-9s %8s %8s %9s %10s %7s\n", "process", "state", "pid", "restarts",
                "last_exit", "uptime_s", "desired");
    for (const auto& p : s.procs)
        std::printf("%-22s %-9s %8d %8d %9d %10.1f %7s\n", p.name.c_str(), p.state.c_str(), p.pid,
                    p.restarts, p.last_exit, p.uptime_s, p.desired.c_str());
}

int cmdClient(const std::string& verb, const std::string& target, const std::string& run_flag,
              bool wait, double timeout_s) {
    try {
        const fs::path sock = clientRunDir(run_flag) / "control.sock";
        if (verb == "status") {
            const StatusReply s = parseStatus(controlRequest(sock.string(), "status"));
            if (!s.ok) {
                std::cerr << "stride-launch: " << s.error << "\n";
                return 1;
            }
            printStatus(s);
            return 0;
        }
        const StatusReply before = parseStatus(controlRequest(sock.string(), "status"));
        const std::string reply =
            controlRequest(sock.string(), verb + (target.empty() ? "" : " " + target));
        if (reply.rfind("ok", 0) != 0) {
            std::cerr << "stride-launch: " << reply;
            return 1;
        }
        if (!wait) return 0;
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
        while (std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            StatusReply s;
            try {
                s = parseStatus(controlRequest(sock.string(), "status"));
            } catch (const std::exception&) {
                if (verb == "shutdown") return 0;  // the launcher has exited
                throw;
            }
            if (verb == "shutdown") continue;
            bool reached = true;
            std::string failed;
            for (const auto& p : s.procs) {
                if (p.name == "lcm-logger" && target == "all") continue;
                if (target != "all" && p.name != target) continue;
                const ProcStatusLine* b = before.find(p.name);
                if (verb == "stop") {
                    reached = reached && (p.state == "stopped" || p.state == "failed");
                } else {
                    const bool restarted = verb != "restart" || (b && p.restarts > b->restarts) ||
                                           (b && b->state != "running");
                    reached = reached && p.state == "running" && restarted;
                    if (p.state == "failed") failed += " " + p.name;
                }
            }
            if (!failed.empty()) {
                std::cerr << "stride-launch: failed:" << failed << " (see the logs in " << s.run_dir
                          << "/logs)\n";
                return 1;
            }
            if (reached) {
                printStatus(s);
                return 0;
            }
        }
        std::cerr << "stride-launch: " << verb << " " << target << ": not done after " << timeout_s
                  << " s\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "stride-launch: " << e.what() << "\n";
        return 1;
    }
}

// Runs CMD as a tool of the running group: in its network (and user) namespace, with its LCM URL
// (LCM_DEFAULT_URL) and STRIDE_RUN_DIR; a group on the host network is joined on the host.
int cmdNsexec(const std::string& run_flag, const std::vector<std::string>& cmd) {
    RunRecord rec;
    fs::path run;
    try {
        run = clientRunDir(run_flag, &rec);
    } catch (const std::exception& e) {
        std::cerr << "stride-launch: " << e.what() << "\n";
        return 1;
    }
    if (const std::string problem = joinGroupNamespaces(rec); !problem.empty()) {
        std::cerr << "stride-launch: " << problem << "\n";
        return 1;
    }
    if (!rec.lcm_url.empty()) setenv("LCM_DEFAULT_URL", rec.lcm_url.c_str(), 1);
    setenv("STRIDE_RUN_DIR", fs::absolute(run).c_str(), 1);
    std::vector<char*> argv;
    for (const auto& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::cerr << "stride-launch: cannot execute " << cmd[0] << ": " << std::strerror(errno) << "\n";
    return 127;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "stride-launch: start, supervise and stop a Stride process group (YAML), with "
        "lcm-logger, per-process logs, respawn and GROUP_STATUS on LCM."};
    app.require_subcommand(1);

    std::string file, out, run_flag, target, logger_prog;
    bool isolated = false, no_isolated = false, no_wait = false;
    double duration = 0.0, timeout = 30.0;
    std::vector<std::string> sets, cmd;

    auto* run = app.add_subcommand("run",
                                   "start GROUP.yaml in the foreground; SIGINT/SIGTERM "
                                   "or --duration stop it");
    run->add_option("group", file, "group file")->required();
    run->add_option("-o,--out", out,
                    "run folder (default: runs/<YYYYmmdd-HHMMSS>, "
                    "runs/latest links to it; STRIDE_RUNS_DIR moves runs/)");
    run->add_flag("--isolated", isolated,
                  "run in a private network namespace (default when the host has no multicast "
                  "route)");
    run->add_flag("--no-isolated", no_isolated,
                  "use the host network even without a multicast "
                  "route");
    run->add_option("-d,--duration", duration, "stop the group after S seconds");
    run->add_option("--set", sets,
                    "NAME=VALUE sets ${NAME}; KEY.PATH=VALUE overrides a value "
                    "(logger.enabled=false, processes.sim.respawn=true)");
    run->add_option("--logger-program", logger_prog, "lcm-logger executable (default: lcm-logger)");

    auto* check = app.add_subcommand("check", "validate GROUP.yaml and print the resolved group");
    check->add_option("group", file, "group file")->required();
    check->add_option("--set", sets, "as for run");

    auto addClient = [&](const char* name, const char* help, bool needs_target) {
        auto* c = app.add_subcommand(name, help);
        if (needs_target) c->add_option("target", target, "process name or 'all'")->required();
        c->add_option("-r,--run", run_flag,
                      "run folder of the launcher (default: env STRIDE_RUN_DIR, else the newest "
                      "running group under runs/)");
        if (std::string(name) != "status") {
            c->add_flag("--no-wait", no_wait, "return once the launcher accepted the request");
            c->add_option("--timeout", timeout, "seconds to wait for the new state")
                ->capture_default_str();
        }
        return c;
    };
    auto* status = addClient("status", "show the state of every process of a running group", false);
    auto* start = addClient("start", "start a process (or all)", true);
    auto* stop = addClient("stop", "stop a process (or all); the launcher keeps running", true);
    auto* restart = addClient("restart", "stop then start a process (or all)", true);
    auto* shutdown = addClient("shutdown", "stop the whole group and end the launcher", false);
    // nsexec is parsed by hand (below): everything after its options is the command.
    app.add_subcommand("nsexec",
                       "[-r RUNDIR] [--] CMD...: run CMD as a tool of a running group "
                       "(its network namespace and LCM URL), e.g. stride-spy");

    if (argc >= 2 && std::string(argv[1]) == "nsexec") {
        int i = 2;
        for (; i < argc; ++i) {
            const std::string a = argv[i];
            if ((a == "-r" || a == "--run") && i + 1 < argc) {
                run_flag = argv[++i];
            } else if (a.rfind("--run=", 0) == 0) {
                run_flag = a.substr(6);
            } else if (a == "-h" || a == "--help") {
                std::cout
                    << "usage: stride-launch nsexec [-r RUNDIR] [--] CMD [ARGS...]\n"
                       "  run CMD as a tool of a running group: its network namespace and LCM URL\n"
                       "  (RUNDIR, else the newest running group in $STRIDE_RUNS_DIR)\n";
                return 0;
            } else if (a == "--") {
                ++i;
                break;
            } else {
                break;
            }
        }
        for (; i < argc; ++i) cmd.push_back(argv[i]);
        if (cmd.empty()) {
            std::cerr << "usage: stride-launch nsexec [-r RUNDIR] [--] CMD [ARGS...]\n";
            return 2;
        }
        return cmdNsexec(run_flag, cmd);
    }
    CLI11_PARSE(app, argc, argv);

    if (run->parsed()) {
        if (isolated && no_isolated) {
            std::cerr << "stride-launch: --isolated and --no-isolated exclude each other\n";
            return 2;
        }
        return cmdRun(file, out, isolated, no_isolated, duration, sets, logger_prog);
    }
    if (check->parsed()) {
        try {
            const GroupConfig cfg = loadChecked(file, runsRoot() / "<run>", sets);
            std::cout << dumpGroupConfig(cfg);
            return 0;
        } catch (const GroupConfigError& e) {
            std::cerr << "stride-launch: bad group file: " << e.what() << "\n";
            return 2;
        }
    }
    for (auto* c : {status, start, stop, restart, shutdown})
        if (c->parsed()) return cmdClient(c->get_name(), target, run_flag, !no_wait, timeout);
    return 2;
}
