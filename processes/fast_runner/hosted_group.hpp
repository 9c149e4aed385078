#pragma once
// The fast lockstep runner's core: a process group (config/groups/*.yaml, the launcher's format)
// hosted in ONE OS process and one thread. Every process is the same class as its own executable
// builds (node::ProcessSpec from its stride_proc_<name> library, parsed from the same exec line);
// their Nodes share one lcm::LCM on LCM's in-process provider (memq://); the simulator's
// node::ClockMaster steps the world one step at a time and each hosted process ticks inside the
// handling of its SIM_CLOCK message (node.hpp, "Hosted mode"), so the payloads are those of the
// multi-process lockstep, byte for byte. The log is written by LCM's own event-log writer
// (lcm::LogFile): a normal .lcmlog, replayable with lcm-logplayer.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "stride/launcher/group_config.hpp"
#include "stride/node/process.hpp"

namespace stride::fast {

// Splits an exec line into words as the shell would for a plain command: blanks separate words,
// '...' and "..." quote (an empty '' is an empty word), backslash escapes. Throws
// std::invalid_argument for what only a shell could run (| ; & < > ` $( unquoted, an unclosed
// quote): the fast runner hosts programs, it does not run shell scripts.
std::vector<std::string> splitCommandLine(const std::string& line);

// The spec of a hostable program (by its file name, e.g. "stride-sim") from its command line
// (argv[0] included), or nullopt-like false when the program is not hostable.
using SpecFromArgv = std::function<node::ProcessSpec(const std::vector<std::string>& argv)>;
struct Hostable {
    std::string program;  // executable file name
    SpecFromArgv spec;
};
// Every program the runner can host.
const std::vector<Hostable>& hostablePrograms();

// The spec of every autostart process of the group, in the group's order. Throws
// std::runtime_error naming the process for an exec line that is not a hostable program's, a bad
// command line, or a wall-clock process.
std::vector<std::pair<const launcher::ProcessConfig*, node::ProcessSpec>> hostedSpecs(
    const launcher::GroupConfig& group);

struct FastRunOptions {
    std::string run_dir;                          // absolute; log and status go here
    double max_wall_s = 0.0;                      // > 0: end the run after this much wall time
    std::function<void(const std::string&)> log;  // status lines (launcher.log); may be empty
};

struct FastRunResult {
    int exit_code = 0;     // 0: the run ended as its group says (the scenario's end, --max-time)
    int64_t steps = 0;     // simulated steps
    double sim_s = 0.0;    // simulated time
    double wall_s = 0.0;   // wall time of the stepping loop (start-up excluded)
    int64_t messages = 0;  // messages handled (and logged when the logger is enabled)
    std::string reason;    // why the run ended
};

// Runs the group to its end. Throws std::runtime_error (or common::ConfigError) for a group that
// cannot be hosted (a program that is not hostable, a wall-clock process, no or two clock masters)
// before anything runs.
FastRunResult runHostedGroup(const launcher::GroupConfig& group, const FastRunOptions& options);

}  // namespace stride::fast
