#pragma once
// A process as a class that a Node hosts: the shape every process main follows, so that the same
// code runs as its own OS process (processMain) or hosted with the others in one OS process over
// an in-process transport (the fast lockstep runner).
//
//   node::ProcessSpec servoDriverSpec(const node::ProcessArgs& args);  // loads + checks config
//   int main(int argc, char** argv) {
//       return node::processMain("servo_driver", "Stride servo driver", argc, argv,
//                                servoDriverSpec);
//   }
//
// The spec's factory builds the process on a Node (subscriptions are made in its constructor);
// the host then calls tick(now_us) at the Node's rate.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "stride/node/node.hpp"
#include "stride/node/options.hpp"

namespace stride::node {

class Process {
  public:
    virtual ~Process() = default;
    // One loop iteration at the loop's time now_us (wall or simulated µs).
    virtual void tick(int64_t now_us) = 0;
};

struct ProcessSpec {
    NodeOptions options;  // rate, clock, LCM URL, real-time
    std::function<std::unique_ptr<Process>(Node&)> make;
};

using ProcessSetup = std::function<ProcessSpec(const ProcessArgs&)>;

// A process's own options beyond the shared ones (optional).
using ExtraOptions = std::function<void(CLI::App&)>;

// The standard main: parses the shared options (and `extra`), builds the spec, runs the process
// on its own Node until SIGINT/SIGTERM; exceptions become exit codes as guardedMain's.
int processMain(const std::string& name, const std::string& description, int argc, char** argv,
                const ProcessSetup& setup, const ExtraOptions& extra = {});

}  // namespace stride::node
