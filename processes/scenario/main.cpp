// scenario: plays a timed script of events on the group's clock, then exits (scenario.cpp).
#include "scenario.hpp"

int main(int argc, char** argv) {
    stride::processes::ScenarioCommandLine cl;
    return stride::node::processMain(
        "scenario", "Stride scenario player", argc, argv,
        [&](const stride::node::ProcessArgs& a) { return stride::processes::scenarioSpec(a, cl); },
        [&](CLI::App& app) { stride::processes::addScenarioOptions(app, cl); });
}
