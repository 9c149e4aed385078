#pragma once
// scenario as a hostable process (stride::node::Process): plays a timed script of operator and
// world events on the group's clock, then stops, which ends the run. See scenario.cpp.

#include <string>

#include "stride/node/process.hpp"

namespace stride::processes {

struct ScenarioCommandLine {
    std::string scenario_path;  // scenario YAML (config/scenarios/)
};
void addScenarioOptions(CLI::App& app, ScenarioCommandLine& cl);

// Loads and checks scenario's configuration and the scenario file; the factory builds the player.
node::ProcessSpec scenarioSpec(const node::ProcessArgs& args, const ScenarioCommandLine& cl);

}  // namespace stride::processes
