#pragma once
// The process supervisor of stride-launch: starts a group in dependency order (lcm-logger first),
// respawns with exponential backoff, stops whole process trees (stop signal, then SIGKILL),
// reports every exit, publishes GROUP_STATUS and serves the control socket.

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "stride/launcher/group_config.hpp"

namespace stride::launcher {

struct SupervisorOptions {
    std::string run_dir;      // absolute; logs/, group.yaml, control.sock, log.lcmlog
    std::string lcm_url;      // for GROUP_STATUS and every process (LCM_DEFAULT_URL)
    double duration_s = 0.0;  // > 0: stop the group after this long
    bool isolated = false;    // informational (status)
    std::string logger_program = "lcm-logger";
    double status_period_s = 1.0;
};

enum class ProcState { Waiting, Running, Stopping, Stopped, Backoff, Failed };
const char* procStateName(ProcState s);

class Supervisor {
  public:
    Supervisor(GroupConfig cfg, SupervisorOptions opt);
    ~Supervisor();
    Supervisor(const Supervisor&) = delete;
    Supervisor& operator=(const Supervisor&) = delete;

    // Runs until the group is stopped (SIGINT/SIGTERM, --duration, `shutdown`, or a
    // stop_group_on_exit process exiting). Returns the launcher's exit code.
    int run();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace stride::launcher
