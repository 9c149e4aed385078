#include "stride/node/process.hpp"

namespace stride::node {

int processMain(const std::string& name, const std::string& description, int argc, char** argv,
                const ProcessSetup& setup, const ExtraOptions& extra) {
    return guardedMain(name, [&] {
        CLI::App app{description};
        ProcessArgs args;
        addProcessOptions(app, args);
        if (extra) extra(app);
        CLI11_PARSE(app, argc, argv);
        const ProcessSpec spec = setup(args);
        Node n(spec.options);
        const std::unique_ptr<Process> p = spec.make(n);
        n.run([&](int64_t now_us) { p->tick(now_us); });
        return 0;
    });
}

}  // namespace stride::node
