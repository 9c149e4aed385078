#pragma once
// Control socket of a running stride-launch: a UNIX stream socket RUNDIR/control.sock. A
// pathname socket reaches a launcher inside a private network namespace too (LCM would not).
//
// Protocol: the client connects and sends one line; the launcher answers and closes.
//   status | start NAME|all | stop NAME|all | restart NAME|all | shutdown
// The answer's first line is "ok" or "error: REASON". `status` then lists tab-separated lines:
//   group NAME / run_dir DIR / launcher_pid PID / lcm_url URL / isolated 0|1 / shutting_down 0|1
//   proc NAME STATE PID RESTARTS LAST_EXIT UPTIME_S DESIRED(run|stop)   (one per process)
// start/stop/restart only set the desired state; clients poll `status` to wait for it.

#include <string>
#include <vector>

namespace stride::launcher {

// Creates, binds and listens (non-blocking); removes a stale socket file. Throws on error.
int listenControlSocket(const std::string& path);
void writeAll(int fd, const std::string& s);
// Sends one request line and returns the whole answer; throws std::runtime_error when no launcher
// answers at `path`.
std::string controlRequest(const std::string& path, const std::string& line,
                           double timeout_s = 5.0);

struct ProcStatusLine {
    std::string name, state, desired;
    int pid = -1, restarts = 0, last_exit = 0;
    double uptime_s = 0.0;
};
struct StatusReply {
    bool ok = false;
    std::string error;
    std::string group, run_dir, lcm_url;
    int launcher_pid = 0;
    bool isolated = false, shutting_down = false;
    std::vector<ProcStatusLine> procs;
    const ProcStatusLine* find(const std::string& name) const;
};
StatusReply parseStatus(const std::string& reply);

}  // namespace stride::launcher
