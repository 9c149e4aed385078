#include "stride/launcher/supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <sstream>
#include <stdexcept>
#include <stride/group_status_t.hpp>

#include "stride/launcher/control.hpp"
#include "stride/launcher/proc_tree.hpp"

extern char** environ;

namespace stride::launcher {

const char* procStateName(ProcState s) {
    switch (s) {
        case ProcState::Waiting:
            return "waiting";
        case ProcState::Running:
            return "running";
        case ProcState::Stopping:
            return "stopping";
        case ProcState::Stopped:
            return "stopped";
        case ProcState::Backoff:
            return "backoff";
        case ProcState::Failed:
            return "failed";
    }
    return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;

double secondsBetween(TimePoint a, TimePoint b) {
    return std::chrono::duration<double>(b - a).count();
}
TimePoint after(TimePoint t, double s) {
    return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

int64_t wallUtime() {
    timeval tv{};
    gettimeofday(&tv, nullptr);
    return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

std::string wallClockText() {
    timeval tv{};
    gettimeofday(&tv, nullptr);
    tm t{};
    localtime_r(&tv.tv_sec, &t);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02d:%02d:%02d.%03d", t.tm_hour, t.tm_min, t.tm_sec,
                  static_cast<int>(tv.tv_usec / 1000));
    return buf;
}

std::string exitText(int code) {
    if (code >= 0) return "exited with code " + std::to_string(code);
    return "killed by signal " + std::to_string(-code) + " (" + signalName(-code) + ")";
}

constexpr int kBackoffInitialMs = 10;  // procman's deputy: 10 ms ...
constexpr int kBackoffMaxMs = 1000;    // ... doubling to 1 s
constexpr double kStableRunS = 1.0;    // a death later than this resets the backoff

struct Proc {
    ProcessConfig cfg;
    bool is_logger = false;
    ProcState state = ProcState::Waiting;
    bool want_run = true;
    bool restart_after_stop = false;
    pid_t pid = -1;   // main process, -1 when not alive
    pid_t pgid = -1;  // its process group (kept after it died, to find the rest of the tree)
    int starts = 0;
    int last_exit_code = 0;
    TimePoint started{}, stop_deadline{}, backoff_until{};
    bool killed = false;
    int next_backoff_ms = kBackoffInitialMs;
    std::string marker;  // STRIDE_LAUNCH_ID=... in the environment of the whole tree
    std::string log_path;
};

}  // namespace

struct Supervisor::Impl {
    GroupConfig cfg;
    SupervisorOptions opt;
    std::vector<Proc> procs;  // logger (if enabled) first, then start order
    std::unique_ptr<lcm::LCM> lcm;
    int sig_fd = -1;
    int listen_fd = -1;
    std::string sock_path;
    struct Client {
        int fd;
        std::string buf;
        TimePoint opened;
    };
    std::vector<Client> clients;
    std::ofstream launcher_log;
    TimePoint t0;
    bool shutting_down = false;
    int shutdown_signals = 0;
    bool all_down_seen = false;
    TimePoint all_down_at{};
    int exit_code = 0;
    bool logger_ready = true;
    TimePoint logger_started{};
    TimePoint last_status{};
    std::string last_status_sig;
    std::vector<std::string> base_env;
    bool startup_failed = false;

    Impl(GroupConfig c, SupervisorOptions o) : cfg(std::move(c)), opt(std::move(o)) {}

    void log(const std::string& msg) {
        const std::string line = "stride-launch[" + cfg.group + "] " + wallClockText() + " " + msg;
        std::cerr << line << std::endl;
        if (launcher_log) launcher_log << line << std::endl;
    }
    void procLog(const Proc& p, const std::string& msg) {
        std::ofstream f(p.log_path, std::ios::app);
        f << "=== stride-launch " << wallClockText() << ": " << msg << " ===" << std::endl;
    }

    Proc* find(const std::string& name) {
        for (auto& p : procs)
            if (p.cfg.name == name) return &p;
        return nullptr;
    }

    void setup() {
        t0 = Clock::now();
        namespace fs = std::filesystem;
        fs::create_directories(fs::path(opt.run_dir) / "logs");
        launcher_log.open(fs::path(opt.run_dir) / "launcher.log", std::ios::app);
        for (char** e = environ; *e != nullptr; ++e) {
            const std::string kv = *e;
            if (kv.rfind("STRIDE_LAUNCH_ID=", 0) == 0) continue;
            base_env.push_back(kv);
        }
        if (cfg.logger.enabled) {
            Proc l;
            l.is_logger = true;
            l.cfg.name = "lcm-logger";
            l.cfg.respawn = true;
            l.cfg.stop_signal = SIGINT;
            l.cfg.stop_timeout_s = cfg.logger.stop_timeout_s;
            l.cfg.nice = cfg.logger.nice;
            l.cfg.realtime_priority = cfg.logger.realtime_priority;
            procs.push_back(l);
            logger_ready = false;
        }
        for (const auto& pc : cfg.processes) {
            Proc p;
            p.cfg = pc;
            p.want_run = pc.autostart;
            procs.push_back(p);
        }
        for (auto& p : procs) {
            p.log_path = (fs::path(opt.run_dir) / "logs" / (p.cfg.name + ".log")).string();
            p.marker = "STRIDE_LAUNCH_ID=" + std::to_string(getpid()) + ":" + p.cfg.name;
        }

        // Children are in their own process groups; orphans of their trees come back to us.
        prctl(PR_SET_CHILD_SUBREAPER, 1);
        sigset_t set;
        sigemptyset(&set);
        for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
        sigprocmask(SIG_BLOCK, &set, nullptr);
        sig_fd = signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);
        if (sig_fd < 0) throw std::runtime_error(std::string("signalfd: ") + std::strerror(errno));
        ::signal(SIGPIPE, SIG_IGN);

        lcm = std::make_unique<lcm::LCM>(opt.lcm_url);
        if (!lcm->good())
            throw std::runtime_error("cannot open LCM " + opt.lcm_url +
                                     " (no multicast route? run with --isolated)");

        sock_path = (fs::path(opt.run_dir) / "control.sock").string();
        listen_fd = listenControlSocket(sock_path);
        log("group '" + cfg.group + "' from " + cfg.file + ", run folder " + opt.run_dir +
            ", LCM " + opt.lcm_url + (opt.isolated ? " (private network namespace)" : ""));
    }

    std::vector<std::string> childEnv(const Proc& p) const {
        std::map<std::string, std::string> env;
        for (const auto& kv : base_env) {
            const auto eq = kv.find('=');
            if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
        for (const auto& [k, v] : cfg.env) env[k] = v;
        for (const auto& [k, v] : p.cfg.env) env[k] = v;
        env["LCM_DEFAULT_URL"] = opt.lcm_url;
        env["STRIDE_RUN_DIR"] = opt.run_dir;
        env["STRIDE_GROUP"] = cfg.group;
        env["STRIDE_PROCESS"] = p.cfg.name;
        env["STRIDE_LAUNCH_ID"] = p.marker.substr(std::string("STRIDE_LAUNCH_ID=").size());
        std::vector<std::string> out;
        for (const auto& [k, v] : env) out.push_back(k + "=" + v);
        return out;
    }

    std::string loggerCommand(bool append) const {
        const std::string file = (std::filesystem::path(opt.run_dir) / cfg.logger.file).string();
        // Debian's lcm-logger 1.3.1: short -l is broken, use --lcm-url=; -f overwrites; a
        // respawned logger appends instead.
        auto q = [](const std::string& s) {
            std::string o = "'";
            for (char c : s) o += (c == '\'') ? std::string("'\\''") : std::string(1, c);
            return o + "'";
        };
        return "exec " + q(opt.logger_program) + " --lcm-url=" + q(opt.lcm_url) +
               " --channel=" + q(cfg.logger.channels) + (append ? " -a " : " -f ") + q(file);
    }

    void spawn(Proc& p) {
        const std::string cmd = p.is_logger ? loggerCommand(p.starts > 0) : p.cfg.exec;
        const std::vector<std::string> env = childEnv(p);
        std::vector<char*> envp;
        for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
        envp.push_back(nullptr);
        const char* argv[] = {"/bin/bash", "-c", cmd.c_str(), nullptr};
        const int log_fd =
            ::open(p.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
        if (log_fd < 0 || null_fd < 0) {
            log("[" + p.cfg.name + "] cannot open " + p.log_path + ": " + std::strerror(errno));
            if (log_fd >= 0) ::close(log_fd);
            if (null_fd >= 0) ::close(null_fd);
            p.state = ProcState::Failed;
            p.want_run = false;
            return;
        }
        const std::string cwd = p.cfg.cwd;
        const int nice = p.cfg.nice;
        const int rt_priority = p.cfg.realtime_priority;
        procLog(p, "start #" + std::to_string(p.starts + 1) + ": " + cmd);
        sigset_t none;
        sigemptyset(&none);
        const pid_t parent = getpid();
        const pid_t pid = fork();
        if (pid == 0) {
            // Child: async-signal-safe calls only.
            setpgid(0, 0);
            prctl(PR_SET_PDEATHSIG, SIGKILL);  // no orphans if the launcher is killed
            if (getppid() != parent) _exit(127);
            dup2(null_fd, 0);
            dup2(log_fd, 1);
            dup2(log_fd, 2);
            struct sigaction dfl {};
            dfl.sa_handler = SIG_DFL;
            for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaction(s, &dfl, nullptr);
            sigprocmask(SIG_SETMASK, &none, nullptr);
            if (rt_priority > 0) {
                sched_param sp{};
                sp.sched_priority = rt_priority;
                if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
                    const char m[] =
                        "stride-launch: SCHED_FIFO refused (needs root or CAP_SYS_NICE); "
                        "running with the niceness instead\n";
                    (void)!write(2, m, sizeof m - 1);
                }
            }
            if (nice != 0 && setpriority(PRIO_PROCESS, 0, nice) != 0) {
                // Not fatal: without root a process cannot raise its priority; it runs at 0.
                const char m[] =
                    "stride-launch: cannot set the niceness (needs root); running at 0\n";
                (void)!write(2, m, sizeof m - 1);
            }
            if (!cwd.empty() && chdir(cwd.c_str()) != 0) {
                const char m[] = "stride-launch: cannot change to the process's cwd\n";
                (void)!write(2, m, sizeof m - 1);
                _exit(126);
            }
            close_range(3, ~0U, 0);
            execve(argv[0], const_cast<char* const*>(argv), envp.data());
            const char m[] = "stride-launch: cannot execute /bin/bash\n";
            (void)!write(2, m, sizeof m - 1);
            _exit(127);
        }
        ::close(log_fd);
        ::close(null_fd);
        if (pid < 0) {
            log("[" + p.cfg.name + "] fork failed: " + std::strerror(errno));
            p.state = ProcState::Failed;
            p.want_run = false;
            return;
        }
        setpgid(pid, pid);  // also here: no race with signals sent right after fork
        p.pid = pid;
        p.pgid = pid;
        p.started = Clock::now();
        p.killed = false;
        ++p.starts;
        p.state = ProcState::Running;
        if (p.is_logger && p.starts == 1) logger_started = p.started;
        log("[" + p.cfg.name + "] started, pid " + std::to_string(pid) +
            (p.starts > 1 ? " (start #" + std::to_string(p.starts) + ")" : ""));
    }

    std::vector<pid_t> members(const Proc& p, const std::vector<ProcInfo>& all) const {
        if (p.pgid <= 0) return {};
        return treeMembers(all, p.pgid, p.pid, getpid(), p.marker);
    }

    void signalTree(const Proc& p, int sig, const std::vector<ProcInfo>& all) {
        if (p.pgid > 0) kill(-p.pgid, sig);
        for (pid_t m : members(p, all)) kill(m, sig);
    }

    void beginStop(Proc& p) {
        if (p.state != ProcState::Running) return;
        p.state = ProcState::Stopping;
        p.stop_deadline = after(Clock::now(), p.cfg.stop_timeout_s);
        p.killed = false;
        log("[" + p.cfg.name + "] stopping: " + signalName(p.cfg.stop_signal) +
            " to its process tree, SIGKILL after " + fmt(p.cfg.stop_timeout_s) + " s");
        procLog(p, "stop: " + signalName(p.cfg.stop_signal));
        signalTree(p, p.cfg.stop_signal, scanProcesses());
    }

    static std::string fmt(double x) {
        char b[32];
        std::snprintf(b, sizeof b, "%.3g", x);
        return b;
    }

    void onExit(Proc& p, int status) {
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
        const double up = secondsBetween(p.started, Clock::now());
        p.last_exit_code = code;
        const pid_t old = p.pid;
        p.pid = -1;
        if (p.state == ProcState::Stopping) {
            log("[" + p.cfg.name + "] " + exitText(code) + " after stop (pid " +
                std::to_string(old) + ", ran " + fmt(up) + " s)");
            procLog(p, exitText(code) + " after stop");
            return;  // Stopping -> Stopped once the rest of its tree is gone
        }
        // Unexpected: reported, never hidden.
        const auto left = members(p, scanProcesses());
        if (!left.empty()) {
            for (pid_t m : left) kill(m, SIGKILL);
            if (p.pgid > 0) kill(-p.pgid, SIGKILL);
        }
        std::string what =
            exitText(code) + " after " + fmt(up) + " s (pid " + std::to_string(old) + ")";
        if (!left.empty())
            what +=
                "; SIGKILL to " + std::to_string(left.size()) + " leftover process(es) of its tree";
        const bool crash = code != 0;
        if (p.is_logger && !logger_ready) {
            log("[" + p.cfg.name + "] " + what + " during start-up: see " + p.log_path);
            procLog(p, what);
            p.state = ProcState::Failed;
            p.want_run = false;
            startup_failed = true;
            exit_code = 1;
            beginShutdown("lcm-logger failed to start");
            return;
        }
        if (p.want_run && p.cfg.respawn && !shutting_down) {
            int delay_ms = kBackoffInitialMs;
            if (up < kStableRunS) {
                delay_ms = p.next_backoff_ms;
                p.next_backoff_ms = std::min(p.next_backoff_ms * 2, kBackoffMaxMs);
            } else {
                p.next_backoff_ms = kBackoffInitialMs * 2;
            }
            p.backoff_until = after(Clock::now(), delay_ms * 1e-3);
            p.state = ProcState::Backoff;
            log("[" + p.cfg.name + "] " + (crash ? "CRASHED: " : "") + what + "; respawn #" +
                std::to_string(p.starts) + " in " + std::to_string(delay_ms) + " ms");
            procLog(p, what + "; respawning in " + std::to_string(delay_ms) + " ms");
        } else {
            p.state = code == 0 ? ProcState::Stopped : ProcState::Failed;
            p.want_run = false;
            log("[" + p.cfg.name + "] " + (crash ? "FAILED: " : "") + what +
                (p.cfg.respawn ? "" : "; not respawned (respawn: false)"));
            procLog(p, what);
        }
        if (p.cfg.essential && !shutting_down) {
            exit_code = code >= 0 ? code : 128 - code;
            log("[" + p.cfg.name + "] ESSENTIAL process " + what +
                ": the group cannot run without it; stopping the group");
            beginShutdown("essential process '" + p.cfg.name + "' " + exitText(code));
        } else if (p.cfg.stop_group_on_exit && !shutting_down) {
            exit_code = code >= 0 ? code : 128 - code;
            beginShutdown("'" + p.cfg.name + "' exited (stop_group_on_exit)");
        }
    }

    void reap() {
        int status = 0;
        pid_t pid;
        while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
            // Not one of ours: an orphan of some tree, re-parented to us (child subreaper).
            for (auto& p : procs) {
                if (p.pid == pid) {
                    onExit(p, status);
                    break;
                }
            }
        }
    }

    void beginShutdown(const std::string& why) {
        if (shutting_down) return;
        shutting_down = true;
        log("stopping the group: " + why);
        for (auto& p : procs) p.restart_after_stop = false;
    }

    bool isDown(const Proc& p) const {
        return p.state != ProcState::Running && p.state != ProcState::Stopping;
    }

    bool canStart(const Proc& p, TimePoint now) const {
        if (shutting_down) return false;
        if (p.is_logger) return true;
        if (!logger_ready) return false;
        TimePoint last_dep{};
        for (const auto& d : p.cfg.depends_on) {
            const Proc* q = nullptr;
            for (const auto& x : procs)
                if (x.cfg.name == d) q = &x;
            if (q == nullptr || q->starts == 0) return false;
            last_dep = std::max(last_dep, q->started);
        }
        if (p.starts == 0 && p.cfg.start_delay_s > 0 && !p.cfg.depends_on.empty() &&
            now < after(last_dep, p.cfg.start_delay_s))
            return false;
        if (p.starts == 0 && p.cfg.start_delay_s > 0 && p.cfg.depends_on.empty() &&
            now < after(t0, p.cfg.start_delay_s))
            return false;
        return true;
    }

    void reconcile() {
        const TimePoint now = Clock::now();
        if (cfg.logger.enabled && !logger_ready) {
            Proc& l = procs.front();
            if (l.state == ProcState::Running) {
                const bool file =
                    std::filesystem::exists(std::filesystem::path(opt.run_dir) / cfg.logger.file);
                // lcm-logger opens the file, then subscribes: a short grace after the file appears.
                if ((file && secondsBetween(logger_started, now) > 0.3) ||
                    secondsBetween(logger_started, now) > 3.0) {
                    logger_ready = true;
                    if (!file) log("warning: lcm-logger has not created its log file after 3 s");
                }
            }
        }
        if (shutting_down) {
            // Reverse dependency order: a process is stopped once everything that depends on it
            // is down; the logger after all others and a quiet period.
            for (auto& p : procs) {
                if (p.is_logger || !p.want_run) continue;
                bool dependents_down = true;
                for (const auto& q : procs)
                    if (std::find(q.cfg.depends_on.begin(), q.cfg.depends_on.end(), p.cfg.name) !=
                            q.cfg.depends_on.end() &&
                        !isDown(q))
                        dependents_down = false;
                if (dependents_down) p.want_run = false;
            }
            bool others_down = true;
            for (const auto& p : procs)
                if (!p.is_logger && !isDown(p)) others_down = false;
            if (others_down && !all_down_seen) {
                all_down_seen = true;
                all_down_at = now;
                publishStatus(true);  // the final state goes into the log too
            }
            if (others_down && cfg.logger.enabled && procs.front().want_run &&
                secondsBetween(all_down_at, now) >= cfg.logger.quiet_period_s)
                procs.front().want_run = false;
        }
        const auto all = scanProcesses();
        for (auto& p : procs) {
            switch (p.state) {
                case ProcState::Waiting:
                case ProcState::Stopped:
                case ProcState::Failed:
                    if (p.want_run && canStart(p, now)) spawn(p);
                    break;
                case ProcState::Backoff:
                    if (!p.want_run || shutting_down) {
                        p.state = ProcState::Stopped;
                        p.want_run = false;
                    } else if (now >= p.backoff_until) {
                        spawn(p);
                    }
                    break;
                case ProcState::Running:
                    if (!p.want_run) beginStop(p);
                    break;
                case ProcState::Stopping: {
                    const auto left = members(p, all);
                    if (p.pid < 0 && left.empty()) {
                        p.state = ProcState::Stopped;
                        log("[" + p.cfg.name + "] stopped");
                        if (p.restart_after_stop && !shutting_down) {
                            p.restart_after_stop = false;
                            p.want_run = true;
                            p.next_backoff_ms = kBackoffInitialMs;
                            spawn(p);
                        }
                    } else if (now >= p.stop_deadline && !p.killed) {
                        p.killed = true;
                        log("[" + p.cfg.name + "] did not stop within " +
                            fmt(p.cfg.stop_timeout_s) + " s: SIGKILL to " +
                            std::to_string(left.size()) + " process(es)");
                        procLog(p, "no exit within stop_timeout_s: SIGKILL");
                        signalTree(p, SIGKILL, all);
                    } else if (p.killed && now >= after(p.stop_deadline, 0.5)) {
                        signalTree(p, SIGKILL, all);  // stragglers that were forking
                        p.stop_deadline = after(now, 0.0);
                    }
                    break;
                }
            }
        }
    }

    std::string statusSignature() const {
        std::string s;
        for (const auto& p : procs)
            s += p.cfg.name + procStateName(p.state) + std::to_string(p.pid) + "/" +
                 std::to_string(p.starts) + "/" + std::to_string(p.last_exit_code) + ";";
        return s;
    }

    stride::group_status_t statusMessage() const {
        stride::group_status_t m;
        m.utime = wallUtime();
        m.group = cfg.group;
        const TimePoint now = Clock::now();
        for (const auto& p : procs) {
            m.name.push_back(p.cfg.name);
            m.state.push_back(procStateName(p.state));
            m.pid.push_back(p.pid);
            m.restarts.push_back(std::max(0, p.starts - 1));
            m.last_exit_code.push_back(p.last_exit_code);
            m.uptime_s.push_back(p.pid > 0 ? secondsBetween(p.started, now) : 0.0);
        }
        m.num_procs = static_cast<int32_t>(m.name.size());
        return m;
    }

    void publishStatus(bool force) {
        const TimePoint now = Clock::now();
        const std::string sig = statusSignature();
        if (!force && sig == last_status_sig &&
            secondsBetween(last_status, now) < opt.status_period_s)
            return;
        last_status_sig = sig;
        last_status = now;
        const auto m = statusMessage();
        lcm->publish("GROUP_STATUS", &m);
    }

    std::string statusText() const {
        std::ostringstream o;
        o << "ok\n";
        o << "group\t" << cfg.group << "\n";
        o << "run_dir\t" << opt.run_dir << "\n";
        o << "launcher_pid\t" << getpid() << "\n";
        o << "lcm_url\t" << opt.lcm_url << "\n";
        o << "isolated\t" << (opt.isolated ? 1 : 0) << "\n";
        o << "shutting_down\t" << (shutting_down ? 1 : 0) << "\n";
        const auto m = statusMessage();
        for (std::size_t i = 0; i < m.name.size(); ++i) {
            o << "proc\t" << m.name[i] << "\t" << m.state[i] << "\t" << m.pid[i] << "\t"
              << m.restarts[i] << "\t" << m.last_exit_code[i] << "\t" << fmt(m.uptime_s[i]) << "\t"
              << (procs[i].want_run ? "run" : "stop") << "\n";
        }
        return o.str();
    }

    std::string command(const std::string& line) {
        std::istringstream in(line);
        std::string verb, target;
        in >> verb >> target;
        if (verb == "status") return statusText();
        if (verb == "shutdown") {
            beginShutdown("shutdown requested on the control socket");
            return "ok\n";
        }
        if (verb != "start" && verb != "stop" && verb != "restart")
            return "error: unknown command '" + verb +
                   "' (status, start, stop, restart, shutdown)\n";
        if (target.empty()) return "error: " + verb + " needs a process name or 'all'\n";
        if (shutting_down) return "error: the group is stopping\n";
        std::vector<Proc*> targets;
        if (target == "all") {
            for (auto& p : procs)
                if (!p.is_logger) targets.push_back(&p);
        } else if (Proc* p = find(target)) {
            targets.push_back(p);
        } else {
            std::string names;
            for (const auto& q : procs) names += " " + q.cfg.name;
            return "error: no process '" + target + "' (processes:" + names + ")\n";
        }
        for (Proc* p : targets) {
            if (verb == "start") {
                p->want_run = true;
                p->restart_after_stop = false;
                if (p->state == ProcState::Backoff) p->backoff_until = Clock::now();
                p->next_backoff_ms = kBackoffInitialMs;
            } else if (verb == "stop") {
                p->want_run = false;
                p->restart_after_stop = false;
            } else {  // restart
                if (p->state == ProcState::Running || p->state == ProcState::Stopping) {
                    p->want_run = false;
                    p->restart_after_stop = true;
                } else {
                    p->want_run = true;
                    if (p->state == ProcState::Backoff) p->backoff_until = Clock::now();
                }
            }
            log("[" + p->cfg.name + "] " + verb + " requested on the control socket");
        }
        reconcile();
        return "ok\n";
    }

    void acceptClients() {
        while (true) {
            const int fd = accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
            if (fd < 0) return;
            clients.push_back({fd, "", Clock::now()});
        }
    }

    void serveClients(const std::vector<pollfd>& pfds, std::size_t first) {
        for (std::size_t i = 0; i < clients.size(); ++i) {
            Client& c = clients[i];
            if (first + i < pfds.size() &&
                (pfds[first + i].revents & (POLLIN | POLLHUP | POLLERR))) {
                char buf[512];
                const ssize_t n = ::read(c.fd, buf, sizeof buf);
                if (n > 0) c.buf.append(buf, static_cast<std::size_t>(n));
                if (n == 0 && c.buf.find('\n') == std::string::npos) c.buf += '\n';
            }
            const auto nl = c.buf.find('\n');
            const bool timed_out = secondsBetween(c.opened, Clock::now()) > 2.0;
            if (nl != std::string::npos || timed_out || c.buf.size() > 4096) {
                const std::string reply =
                    nl != std::string::npos ? command(c.buf.substr(0, nl)) : "error: no command\n";
                writeAll(c.fd, reply);
                ::close(c.fd);
                c.fd = -1;
            }
        }
        clients.erase(std::remove_if(clients.begin(), clients.end(),
                                     [](const Client& c) { return c.fd < 0; }),
                      clients.end());
    }

    bool done() const {
        if (!shutting_down) return false;
        for (const auto& p : procs)
            if (!isDown(p)) return false;
        return all_down_seen;
    }

    int pollTimeoutMs() const {
        const TimePoint now = Clock::now();
        // Next 1 Hz status publication.
        double t = std::max(0.0, opt.status_period_s - secondsBetween(last_status, now));
        for (const auto& p : procs) {
            if (p.state == ProcState::Stopping) t = std::min(t, 0.02);
            if (p.state == ProcState::Backoff)
                t = std::min(t, std::max(0.0, secondsBetween(now, p.backoff_until)));
            if ((p.state == ProcState::Waiting || p.state == ProcState::Stopped) && p.want_run)
                t = std::min(t, 0.02);
        }
        if (!logger_ready || shutting_down || !clients.empty()) t = std::min(t, 0.02);
        if (opt.duration_s > 0 && !shutting_down)
            t = std::min(t, std::max(0.0, opt.duration_s - secondsBetween(t0, now)));
        return static_cast<int>(std::ceil(t * 1000.0));
    }

    int loop() {
        reconcile();
        publishStatus(true);
        while (!done()) {
            std::vector<pollfd> pfds;
            pfds.push_back({sig_fd, POLLIN, 0});
            pfds.push_back({listen_fd, POLLIN, 0});
            for (const auto& c : clients) pfds.push_back({c.fd, POLLIN, 0});
            const int r = ::poll(pfds.data(), pfds.size(), pollTimeoutMs());
            if (r < 0 && errno != EINTR)
                throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
            if (pfds[0].revents & POLLIN) {
                signalfd_siginfo si{};
                while (::read(sig_fd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
                    if (si.ssi_signo == SIGCHLD) continue;
                    ++shutdown_signals;
                    if (shutdown_signals == 1) {
                        beginShutdown(signalName(static_cast<int>(si.ssi_signo)) + " received");
                    } else {
                        log(signalName(static_cast<int>(si.ssi_signo)) +
                            " again: SIGKILL to every process tree now");
                        const auto all = scanProcesses();
                        for (auto& p : procs) {
                            if (p.state == ProcState::Running || p.state == ProcState::Stopping) {
                                if (p.state == ProcState::Running) p.state = ProcState::Stopping;
                                p.want_run = false;
                                p.killed = true;
                                p.stop_deadline = Clock::now();
                                signalTree(p, SIGKILL, all);
                            }
                        }
                    }
                }
                reap();  // SIGCHLD or not: cheap, and signals coalesce
            }
            if (pfds[1].revents & POLLIN) acceptClients();
            serveClients(pfds, 2);
            reap();
            if (opt.duration_s > 0 && !shutting_down &&
                secondsBetween(t0, Clock::now()) >= opt.duration_s)
                beginShutdown("--duration " + fmt(opt.duration_s) + " s reached");
            reconcile();
            publishStatus(false);
        }
        publishStatus(true);
        // Last sweep: nothing of ours may outlive the launcher.
        const auto left = descendants(scanProcesses(), getpid());
        if (!left.empty()) {
            log("warning: " + std::to_string(left.size()) +
                " stray process(es) left in the launcher's tree: SIGKILL");
            for (pid_t p : left) kill(p, SIGKILL);
            usleep(50000);
            while (waitpid(-1, nullptr, WNOHANG) > 0) {
            }
        }
        log("group stopped" + (exit_code != 0 ? ", exit code " + std::to_string(exit_code) : ""));
        return exit_code;
    }

    ~Impl() {
        for (auto& c : clients) ::close(c.fd);
        if (listen_fd >= 0) {
            ::close(listen_fd);
            ::unlink(sock_path.c_str());
        }
        if (sig_fd >= 0) ::close(sig_fd);
    }
};

Supervisor::Supervisor(GroupConfig cfg, SupervisorOptions opt)
    : impl_(std::make_unique<Impl>(std::move(cfg), std::move(opt))) {}
Supervisor::~Supervisor() = default;

int Supervisor::run() {
    impl_->setup();
    return impl_->loop();
}

}  // namespace stride::launcher
