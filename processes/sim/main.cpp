// sim: the Bullet simulator, and in lockstep the group's clock master (sim_process.cpp).
#include "sim_process.hpp"

int main(int argc, char** argv) {
    stride::processes::SimCommandLine cl;
    return stride::node::processMain(
        "sim", "Stride Bullet simulator", argc, argv,
        [&](const stride::node::ProcessArgs& a) { return stride::processes::simSpec(a, cl); },
        [&](CLI::App& app) { stride::processes::addSimOptions(app, cl); });
}
