#include "stride/node/options.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "stride/common/params.hpp"

namespace stride::node {

void addProcessOptions(CLI::App& app, ProcessArgs& args) {
    app.add_option("--config", args.config_path, "process configuration YAML")->required();
    app.add_option("--config-overlay", args.config_overlays,
                   "FILE[:FILE...]: YAML merged over --config key by key, in order "
                   "(repeatable; empty entries are ignored), e.g. "
                   "config/overlays/closed-loop.yaml")
        ->expected(1)
        ->take_all();
    app.add_option("--robot", args.robot_dir, "robot folder (robot.urdf, robot.yaml)");
    app.add_option("--clock", args.clock, "wall (real time) or sim (lockstep on SIM_CLOCK)")
        ->check(CLI::IsMember({"wall", "sim"}));
    app.add_option("--lcm-url", args.lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, ttl=0)");
    app.add_option("--run-dir", args.run_dir, "run folder: resolved config goes to config/");
    app.add_flag("--realtime", args.realtime, "SCHED_FIFO + mlockall");
    app.add_flag("--no-channel-filter", args.no_channel_filter,
                 "udpm://: receive every channel's datagrams (no kernel channel filter)");
}

common::Config loadProcessSection(const ProcessArgs& args, const std::string& name) {
    static const std::vector<std::string> known = {
        "sim", "scenario", "servo_driver", "state_estimator", "step_planner", "walking_control"};
    std::vector<std::string> overlays;
    for (const auto& list : args.config_overlays) {
        std::stringstream ss(list);
        for (std::string o; std::getline(ss, o, ':');)
            if (!o.empty()) overlays.push_back(o);
    }
    auto root = common::Config::loadFiles(args.config_path, overlays);
    for (const auto& kv : root.node()) {
        const auto key = kv.first.as<std::string>();
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            root.fail(key,
                      "not a process section (known: sim, scenario, servo_driver, state_estimator, "
                      "step_planner, walking_control)");
        }
    }
    return root.section(name);
}

NodeOptions nodeOptions(const std::string& name, const ProcessArgs& args,
                        const common::Config& section) {
    NodeOptions o;
    o.name = name;
    o.rate_hz = section.getInRange("rate_hz", 1.0, 20000.0);
    o.tick_on = common::readParams<TickParams>(section).tick_on;
    o.clock = args.clock == "sim" ? ClockMode::Sim : ClockMode::Wall;
    o.lcm_url = args.lcm_url;
    o.realtime = args.realtime;
    o.kernel_channel_filter = !args.no_channel_filter;
    return o;
}

void saveResolvedConfig(const ProcessArgs& args, const std::string& name,
                        const common::Config& section) {
    if (args.run_dir.empty()) return;
    const auto dir = std::filesystem::path(args.run_dir) / "config";
    std::filesystem::create_directories(dir);
    std::ofstream out(dir / (name + ".yaml"));
    out << "# " << name << ": resolved configuration (file values and defaults) from "
        << section.file() << "\n"
        << section.dumpResolved();
}

int guardedMain(const std::string& name, const std::function<int()>& main_body) {
    try {
        return main_body();
    } catch (const common::ConfigError& e) {
        std::fprintf(stderr, "%s: configuration error: %s\n", name.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: fatal: %s\n", name.c_str(), e.what());
        return 1;
    }
}

}  // namespace stride::node
