#pragma once
// Process group files of stride-launch (YAML), with ${VAR} expansion and --set overrides. Every
// problem is reported as "FILE:LINE: KEY: REASON" before anything is started.
//
// Schema (see tools/launcher/README.md):
//   group: NAME                       required, [A-Za-z0-9_.-]+
//   vars: {NAME: VALUE, ...}          variables for ${NAME} (override with --set NAME=VALUE)
//   env: {NAME: VALUE, ...}           environment of every process; LCM_DEFAULT_URL here is also
//                                     the launcher's own LCM URL (GROUP_STATUS)
//   logger:                           lcm-logger, started first and stopped last
//     enabled: false
//     channels: ".*"                  regex of the channels to log
//     file: log.lcmlog                relative to the run folder
//     quiet_period_s: 0.75            wait after the last process stopped before stopping it
//   processes:
//     - name: NAME                    required, unique, [A-Za-z0-9_.-]+
//       exec: "prog args"             required, run with /bin/bash -c
//       respawn: false
//       stop_signal: SIGINT           SIGINT|SIGTERM|SIGHUP|SIGQUIT|SIGUSR1|SIGUSR2|SIGKILL|number
//       stop_timeout_s: 3             then SIGKILL of the whole process tree
//       depends_on: [NAME, ...]       started after these (and stopped before them)
//       start_delay_s: 0              wait after the last dependency started
//       env: {NAME: VALUE}
//       cwd: DIR
//       autostart: true               false: only by `stride-launch start NAME`
//       stop_group_on_exit: false     true: when it exits, stop the group (exit code = its code)
//       essential: false              true: the group cannot run without it: any exit the
//                                     launcher did not ask for stops the group, with a message
//                                     naming it (exit code: its code, 128+signal; 0 stays 0);
//                                     not respawned (respawn: true with it is an error)

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::launcher {

class GroupConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ProcessConfig {
    std::string name;
    std::string exec;
    bool respawn = false;
    int stop_signal = 2;  // SIGINT
    double stop_timeout_s = 3.0;
    std::vector<std::string> depends_on;
    double start_delay_s = 0.0;
    std::map<std::string, std::string> env;
    std::string cwd;
    bool autostart = true;
    bool stop_group_on_exit = false;
    bool essential = false;
    int nice = 0;  // scheduling niceness of the process (-20 .. 19; < 0 needs root)
    // SCHED_FIFO priority (1 .. 99; 0: normal scheduling). Needs root or CAP_SYS_NICE; refused,
    // the process runs with `nice` and a warning in its log.
    int realtime_priority = 0;
};

struct LoggerConfig {
    bool enabled = false;
    std::string channels = ".*";
    std::string file = "log.lcmlog";
    double quiet_period_s = 0.75;
    double stop_timeout_s = 3.0;
    // Niceness of lcm-logger. The logger is the one reader that lockstep does not wait for, and
    // lcm-logger 1.3.1 keeps LCM's default of 30 queued messages per subscription: starved for a
    // few milliseconds behind busy processes it drops datagrams. < 0 (root) keeps it ahead;
    // realtime_priority (SCHED_FIFO) keeps it ahead for sure: it blocks on its socket, so it
    // takes no more CPU than it needs (measured: 3 lockstep groups at once on 2 cores, 2 of 3
    // logs lost datagrams at nice -10, none of 6 at SCHED_FIFO 5).
    int nice = 0;
    int realtime_priority = 0;
};

struct GroupConfig {
    std::string file;  // the group file as given
    std::string group;
    std::map<std::string, std::string> vars;  // resolved
    std::map<std::string, std::string> env;
    LoggerConfig logger;
    std::vector<ProcessConfig> processes;  // in start order (dependencies first)
    const ProcessConfig* find(const std::string& name) const;
};

// Loads and validates a group file. `builtin_vars` (BIN, ROOT, RUNDIR, ...) are available to
// ${VAR}; `sets` are "--set" arguments: NAME=VALUE sets a variable, a dotted KEY=VALUE
// (logger.enabled=false, env.NAME=V, processes.NAME.respawn=true) overrides a value of the file.
// Lookup order of ${NAME}: --set, vars:, builtins, the environment; ${NAME:-default} gives a
// default, $$ a literal $.
GroupConfig loadGroupConfig(const std::string& path,
                            const std::map<std::string, std::string>& builtin_vars,
                            const std::vector<std::string>& sets);
GroupConfig parseGroupConfig(const std::string& yaml_text, const std::string& origin,
                             const std::map<std::string, std::string>& builtin_vars,
                             const std::vector<std::string>& sets);

// The built-in variables of a group file: BIN (bin_dir), ROOT (source_root, or $STRIDE_ROOT when
// set), CONFIG_DIR (ROOT/config), GROUP_DIR (the group file's folder), RUNDIR (run_dir).
std::map<std::string, std::string> builtinVars(const std::string& group_file,
                                               const std::string& run_dir,
                                               const std::string& bin_dir,
                                               const std::string& source_root);

// The resolved configuration as YAML (every default written out; loadable again).
std::string dumpGroupConfig(const GroupConfig& cfg);

// "SIGINT" / "INT" / "2" -> 2; -1 if not a known signal.
int parseSignal(const std::string& s);
std::string signalName(int sig);

}  // namespace stride::launcher
