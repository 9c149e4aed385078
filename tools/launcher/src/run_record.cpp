#include "stride/launcher/run_record.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace stride::launcher {

namespace {

std::string localTimeText(int64_t unix_us) {
    const std::time_t t = static_cast<std::time_t>(unix_us / 1000000);
    std::tm tm{};
    localtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
    return buf;
}

int64_t unixUs() {
    timeval tv{};
    gettimeofday(&tv, nullptr);
    return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

std::string nsLink(const std::string& pid, const char* ns) {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/" + pid + "/ns/" + ns, ec);
    return ec ? std::string() : p.string();
}

}  // namespace

uint64_t processStartTicks(int pid) {
    if (pid <= 0) return 0;
    std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(f, line)) return 0;
    // "PID (COMM) STATE ..." where COMM may hold spaces and parentheses: fields after the last ')'.
    const auto close = line.rfind(')');
    if (close == std::string::npos) return 0;
    std::istringstream in(line.substr(close + 1));
    std::string field;
    for (int i = 3; i <= 22; ++i) {
        if (!(in >> field)) return 0;
    }
    try {
        return std::stoull(field);
    } catch (const std::exception&) {
        return 0;
    }
}

RunRecord recordForThisProcess(const std::string& group, bool isolated, const std::string& url) {
    RunRecord r;
    r.group = group;
    r.launcher_pid = static_cast<int>(getpid());
    r.launcher_start_ticks = processStartTicks(r.launcher_pid);
    r.started_unix_us = unixUs();
    r.started = localTimeText(r.started_unix_us);
    r.isolated = isolated;
    r.net_ns = nsLink("self", "net");
    r.user_ns = nsLink("self", "user");
    r.lcm_url = url;
    return r;
}

void markStopped(RunRecord* r, int exit_code) {
    r->state = "stopped";
    r->stopped = localTimeText(unixUs());
    r->exit_code = exit_code;
}

void writeRunRecord(const fs::path& run_dir, const RunRecord& r) {
    std::ostringstream o;
    o << "state\t" << r.state << "\n"
      << "group\t" << r.group << "\n"
      << "launcher_pid\t" << r.launcher_pid << "\n"
      << "launcher_start_ticks\t" << r.launcher_start_ticks << "\n"
      << "started_unix_us\t" << r.started_unix_us << "\n"
      << "started\t" << r.started << "\n"
      << "isolated\t" << (r.isolated ? 1 : 0) << "\n"
      << "net_ns\t" << r.net_ns << "\n"
      << "user_ns\t" << r.user_ns << "\n"
      << "lcm_url\t" << r.lcm_url << "\n";
    if (r.state == "stopped")
        o << "stopped\t" << r.stopped << "\nexit_code\t" << r.exit_code << "\n";
    const fs::path final_path = run_dir / kRunRecordFile;
    const fs::path tmp = final_path.string() + ".tmp";
    {
        std::ofstream f(tmp, std::ios::trunc);
        f << o.str();
        if (!f.flush()) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw std::runtime_error("cannot write " + final_path.string() + ": " + ec.message());
}

bool readRunRecord(const fs::path& run_dir, RunRecord* r, std::string* why) {
    const fs::path path = run_dir / kRunRecordFile;
    std::ifstream f(path);
    if (!f) {
        *why = fs::is_directory(run_dir)
                   ? run_dir.string() + " has no " + kRunRecordFile + ": not a stride-launch run"
                   : "no run folder " + run_dir.string();
        return false;
    }
    RunRecord out;
    out.state.clear();
    for (std::string line; std::getline(f, line);) {
        const auto tab = line.find('\t');
        if (tab == std::string::npos) continue;
        const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
        try {
            if (k == "state")
                out.state = v;
            else if (k == "group")
                out.group = v;
            else if (k == "launcher_pid")
                out.launcher_pid = std::stoi(v);
            else if (k == "launcher_start_ticks")
                out.launcher_start_ticks = std::stoull(v);
            else if (k == "started_unix_us")
                out.started_unix_us = std::stoll(v);
            else if (k == "started")
                out.started = v;
            else if (k == "isolated")
                out.isolated = v == "1";
            else if (k == "net_ns")
                out.net_ns = v;
            else if (k == "user_ns")
                out.user_ns = v;
            else if (k == "lcm_url")
                out.lcm_url = v;
            else if (k == "stopped")
                out.stopped = v;
            else if (k == "exit_code")
                out.exit_code = std::stoi(v);
        } catch (const std::exception&) {
            *why = path.string() + ": bad value of " + k + ": '" + v + "'";
            return false;
        }
    }
    if (out.launcher_pid <= 0 || (out.state != "running" && out.state != "stopped")) {
        *why = path.string() + ": incomplete record (no launcher_pid or state)";
        return false;
    }
    *r = out;
    return true;
}

std::string notRunningReason(const fs::path& run_dir, const RunRecord& r) {
    const std::string run = "run " + run_dir.string() + " (group '" + r.group + "')";
    if (r.state == "stopped")
        return run + " is not running: the group stopped at " + r.stopped + " (exit code " +
               std::to_string(r.exit_code) + ")";
    const uint64_t ticks = processStartTicks(r.launcher_pid);
    if (ticks == 0 || ticks != r.launcher_start_ticks)
        return run + " is not running: its launcher (pid " + std::to_string(r.launcher_pid) +
               ", started " + r.started + ") is gone without stopping the group (killed?)";
    return "";
}

bool findRunningGroup(const fs::path& run_dir, const fs::path& runs_root, fs::path* found,
                      RunRecord* record, std::string* why) {
    if (!run_dir.empty()) {
        RunRecord r;
        if (!readRunRecord(run_dir, &r, why)) return false;
        *why = notRunningReason(run_dir, r);
        if (!why->empty()) return false;
        *found = run_dir;
        *record = r;
        return true;
    }
    std::error_code ec;
    bool any = false;
    fs::path newest_stopped;
    int64_t newest_stopped_us = -1;
    for (const auto& e : fs::directory_iterator(runs_root, ec)) {
        if (e.is_symlink() || !e.is_directory()) continue;  // runs/latest is a link
        RunRecord r;
        std::string ignored;
        if (!readRunRecord(e.path(), &r, &ignored)) continue;
        if (notRunningReason(e.path(), r).empty()) {
            if (!any || r.started_unix_us > record->started_unix_us) {
                *found = e.path();
                *record = r;
            }
            any = true;
        } else if (r.started_unix_us > newest_stopped_us) {
            newest_stopped_us = r.started_unix_us;
            newest_stopped = e.path();
        }
    }
    if (any) return true;
    *why = "no running group in " + runs_root.string() +
           (newest_stopped.empty()
                ? std::string()
                : " (the newest run, " + newest_stopped.string() + ", has stopped)") +
           "; start one with `tools/stride launch sim --interactive`, or name the run folder";
    return false;
}

std::string joinGroupNamespaces(const RunRecord& r) {
    const std::string pid = std::to_string(r.launcher_pid);
    for (const char* ns : {"user", "net"}) {
        const std::string theirs = nsLink(pid, ns);
        if (theirs.empty()) return "launcher " + pid + " is not running";
        if (theirs == nsLink("self", ns)) continue;
        const int fd = ::open(("/proc/" + pid + "/ns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0 || setns(fd, 0) != 0) {
            const std::string e = std::strerror(errno);
            if (fd >= 0) ::close(fd);
            return std::string("cannot join the ") + ns + " namespace of launcher " + pid + ": " +
                   e + " (run as root, or as the user who started the group)";
        }
        ::close(fd);
    }
    return "";
}

}  // namespace stride::launcher
