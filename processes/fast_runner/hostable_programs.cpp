#include <filesystem>
#include <stdexcept>

#include "hosted_group.hpp"
#include "scenario.hpp"
#include "servo_driver.hpp"
#include "sim_process.hpp"
#include "state_estimator.hpp"
#include "step_planner.hpp"
#include "walking_control.hpp"

namespace stride::fast {

std::vector<std::string> splitCommandLine(const std::string& line) {
    std::vector<std::string> words;
    std::string w;
    bool in_word = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(w);
            w.clear();
            in_word = false;
        } else if (c == '\'' || c == '"') {
            const std::size_t end = line.find(c, i + 1);
            if (end == std::string::npos) throw std::invalid_argument("unclosed quote in: " + line);
            const std::string quoted = line.substr(i + 1, end - i - 1);
            if (c == '"' && quoted.find_first_of("$`\\") != std::string::npos)
                throw std::invalid_argument("shell expansion inside \"...\" in: " + line);
            w += quoted;
            in_word = true;
            i = end;
        } else if (c == '\\') {
            if (i + 1 >= line.size()) throw std::invalid_argument("trailing backslash in: " + line);
            w += line[++i];
            in_word = true;
        } else if (std::string("|;&<>`$(){}*?~#").find(c) != std::string::npos) {
            throw std::invalid_argument(
                std::string("'") + c +
                "' needs a shell, which the fast runner does not use: " + line);
        } else {
            w += c;
            in_word = true;
        }
    }
    if (in_word) words.push_back(w);
    return words;
}

const std::vector<Hostable>& hostablePrograms() {
    using node::ProcessArgs;
    using node::specFromCommandLine;
    static const std::vector<Hostable> table = {
        {"stride-sim",
         [](const std::vector<std::string>& argv) {
             processes::SimCommandLine cl;
             return specFromCommandLine(
                 "Stride Bullet simulator", argv,
                 [&](const ProcessArgs& a) { return processes::simSpec(a, cl); },
                 [&](CLI::App& app) { processes::addSimOptions(app, cl); });
         }},
        {"stride-servo-driver",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride servo driver", argv, processes::servoDriverSpec);
         }},
        {"stride-state-estimator",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride state estimator", argv,
                                        processes::stateEstimatorSpec);
         }},
        {"stride-step-planner",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride step planner", argv, processes::stepPlannerSpec);
         }},
        {"stride-walking-control",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride walking control", argv,
                                        walking_control::walkingControlSpec);
         }},
        {"stride-scenario",
         [](const std::vector<std::string>& argv) {
             processes::ScenarioCommandLine cl;
             return specFromCommandLine(
                 "Stride scenario player", argv,
                 [&](const ProcessArgs& a) { return processes::scenarioSpec(a, cl); },
                 [&](CLI::App& app) { processes::addScenarioOptions(app, cl); });
         }},
    };
    return table;
}

std::vector<std::pair<const launcher::ProcessConfig*, node::ProcessSpec>> hostedSpecs(
    const launcher::GroupConfig& group) {
    std::vector<std::pair<const launcher::ProcessConfig*, node::ProcessSpec>> specs;
    for (const auto& pc : group.processes) {
        if (!pc.autostart) continue;
        std::vector<std::string> argv;
        try {
            argv = splitCommandLine(pc.exec);
        } catch (const std::invalid_argument& e) {
            throw std::runtime_error("[" + pc.name + "] exec: " + e.what());
        }
        if (argv.empty()) throw std::runtime_error("[" + pc.name + "] exec is empty");
        const std::string program = std::filesystem::path(argv[0]).filename().string();
        const Hostable* h = nullptr;
        for (const auto& entry : hostablePrograms())
            if (entry.program == program) h = &entry;
        if (h == nullptr) {
            std::string known;
            for (const auto& entry : hostablePrograms()) known += " " + entry.program;
            throw std::runtime_error("[" + pc.name + "] program '" + program +
                                     "' cannot be hosted (hostable:" + known + ")");
        }
        node::ProcessSpec spec;
        try {
            spec = h->spec(argv);
        } catch (const node::CommandLineExit& e) {
            throw std::runtime_error("[" + pc.name + "] bad command line (exit " +
                                     std::to_string(e.code) + "): " + pc.exec);
        }
        if (spec.options.clock != node::ClockMode::Sim)
            throw std::runtime_error("[" + pc.name +
                                     "] runs on the wall clock: the fast runner hosts lockstep "
                                     "groups only (--clock sim)");
        specs.emplace_back(&pc, std::move(spec));
    }

    return specs;
}

}  // namespace stride::fast
