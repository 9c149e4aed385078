#pragma once
// A process as a class that a Node hosts: the shape every process main follows, so that the same
// code runs as its own OS process (processMain) or hosted with the others in one OS process over
// an in-process transport (the fast lockstep runner, processes/fast_runner).
//
//   node::ProcessSpec servoDriverSpec(const node::ProcessArgs& args);  // loads + checks config
//   int main(int argc, char** argv) {
//       return node::processMain("servo_driver", "Stride servo driver", argc, argv,
//                                servoDriverSpec);
//   }
//
// The spec's factory builds the process on a Node (subscriptions are made in its constructor);
// the host then calls tick(now_us) at the Node's rate. The lockstep clock master (the simulator)
// is driven through its ClockMaster instead: it makes the clock the others tick on.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stride/node/node.hpp"
#include "stride/node/options.hpp"

namespace stride::node {

// The lockstep clock master's side of a process (the simulator): one simulated step at a time.
class ClockMaster {
  public:
    virtual ~ClockMaster() = default;
    // Waits until the configured participants have said hello (or the start-up timeout).
    virtual void waitForParticipants() = 0;
    // One step: publishes the outputs and SIM_CLOCK of the current step, handles messages until
    // every participant has answered, then advances the world. False when the run is over
    // (--max-time reached or a stop requested).
    virtual bool step() = 0;
};

class Process {
  public:
    virtual ~Process() = default;
    // One loop iteration at the loop's time now_us (wall or simulated µs).
    virtual void tick(int64_t now_us) = 0;
    // Non-null for the lockstep clock master: in lockstep (--clock sim) the host drives it step by
    // step instead of ticking it on SIM_CLOCK.
    virtual ClockMaster* clockMaster() { return nullptr; }
};

struct ProcessSpec {
    NodeOptions options;  // rate, clock, LCM URL, real-time
    std::function<std::unique_ptr<Process>(Node&)> make;
};

using ProcessSetup = std::function<ProcessSpec(const ProcessArgs&)>;

// A process's own options beyond the shared ones (optional).
using ExtraOptions = std::function<void(CLI::App&)>;

// Thrown by specFromCommandLine for --help (code 0) or a command line CLI11 refuses (code != 0),
// after CLI11 printed its message.
struct CommandLineExit {
    int code = 0;
};

// Parses a process's command line (argv[0] is the program) into its spec: the shared options,
// `extra`, then setup(args). What processMain and the fast runner's hosting share.
ProcessSpec specFromCommandLine(const std::string& description,
                                const std::vector<std::string>& argv, const ProcessSetup& setup,
                                const ExtraOptions& extra = {});

// Runs a built process on its own Node: the lockstep clock master step by step (clockMaster()),
// any other process on the Node's loop (Node::run), until SIGINT/SIGTERM or a stop.
void runProcess(Node& n, Process& p);

// The standard main: parses the shared options (and `extra`), builds the spec, runs the process
// on its own Node until SIGINT/SIGTERM; exceptions become exit codes as guardedMain's.
int processMain(const std::string& name, const std::string& description, int argc, char** argv,
                const ProcessSetup& setup, const ExtraOptions& extra = {});

}  // namespace stride::node
