#include "stride/node/process.hpp"

#include <cstdio>

#include "stride/node/resource_usage.hpp"

namespace stride::node {

ProcessSpec specFromCommandLine(const std::string& description,
                                const std::vector<std::string>& argv, const ProcessSetup& setup,
                                const ExtraOptions& extra) {
    CLI::App app{description};
    ProcessArgs args;
    addProcessOptions(app, args);
    if (extra) extra(app);
    std::vector<std::string> reversed(argv.rbegin(), argv.rend());
    if (!reversed.empty()) {
        app.name(reversed.back());
        reversed.pop_back();
    }
    try {
        app.parse(reversed);  // CLI11 takes the arguments last-first
    } catch (const CLI::ParseError& e) {
        throw CommandLineExit{app.exit(e)};
    }
    return setup(args);
}

void runProcess(Node& n, Process& p) {
    ClockMaster* master = p.clockMaster();
    if (master != nullptr && n.options().clock == ClockMode::Sim) {
        master->waitForParticipants();
        while (!n.stopRequested() && master->step()) {
        }
        return;
    }
    n.run([&](int64_t now_us) { p.tick(now_us); });
}

int processMain(const std::string& name, const std::string& description, int argc, char** argv,
                const ProcessSetup& setup, const ExtraOptions& extra) {
    return guardedMain(name, [&] {
        ProcessSpec spec;
        try {
            spec = specFromCommandLine(description, std::vector<std::string>(argv, argv + argc),
                                       setup, extra);
        } catch (const CommandLineExit& e) {
            return e.code;
        }
        Node n(spec.options);
        const std::unique_ptr<Process> p = spec.make(n);
        runProcess(n, *p);
        // The process's whole cost, load-independent (tools/bench reads it from the log).
        std::fprintf(stderr, "%s\n",
                     formatResourceUsage(spec.options.name, resourceUsageOfThisProcess()).c_str());
        return 0;
    });
}

}  // namespace stride::node
