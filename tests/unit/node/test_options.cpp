// The shared process command line: --config with --config-overlay lists, as the groups pass them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../temp_dir.hpp"
#include "stride/node/options.hpp"

using namespace stride;

TEST(ProcessOptions, OverlayListsMergeInOrderAndEmptyOnesAreIgnored) {
    const stride::test_util::TempDir tmp("options");
    const std::filesystem::path dir = tmp.str();
    const std::string base = (dir / "p.yaml").string(), a = (dir / "a.yaml").string(),
                      b = (dir / "b.yaml").string();
    std::ofstream(base) << "walking_control:\n  rate_hz: 200\n  feedback: {enabled: false}\n"
                           "  step_plan: {enabled: false}\n";
    std::ofstream(a) << "walking_control:\n  feedback: {enabled: true}\n  rate_hz: 100\n";
    std::ofstream(b) << "walking_control:\n  step_plan: {enabled: true}\n  rate_hz: 50\n";

    auto parse = [&](std::vector<std::string> argv) {
        CLI::App app;
        node::ProcessArgs args;
        node::addProcessOptions(app, args);
        argv.insert(argv.begin(), "prog");
        std::vector<char*> c;
        for (auto& s : argv) c.push_back(s.data());
        app.parse(static_cast<int>(c.size()), c.data());
        return args;
    };
    // The group's form: one (possibly empty) list.
    auto args = parse({"--config", base, "--config-overlay", a + ":" + b});
    auto wc = node::loadProcessSection(args, "walking_control");
    EXPECT_TRUE(wc.section("feedback").get<bool>("enabled"));
    EXPECT_TRUE(wc.section("step_plan").get<bool>("enabled"));
    EXPECT_DOUBLE_EQ(wc.get<double>("rate_hz"), 50.0);  // the later overlay wins
    // Repeated flags, and empty entries (an unset group variable) ignored.
    args = parse({"--config", base, "--config-overlay", "", "--config-overlay", ":" + a + ":"});
    wc = node::loadProcessSection(args, "walking_control");
    EXPECT_TRUE(wc.section("feedback").get<bool>("enabled"));
    EXPECT_FALSE(wc.section("step_plan").get<bool>("enabled"));
    EXPECT_DOUBLE_EQ(wc.get<double>("rate_hz"), 100.0);
    // No overlay at all: the file alone.
    args = parse({"--config", base, "--config-overlay", ""});
    EXPECT_EQ(node::loadProcessSection(args, "walking_control").file(), base);
    // A missing overlay stops start-up, naming it.
    args = parse({"--config", base, "--config-overlay", (dir / "nope.yaml").string()});
    try {
        node::loadProcessSection(args, "walking_control");
        ADD_FAILURE() << "a missing overlay was accepted";
    } catch (const common::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("nope.yaml: cannot open"), std::string::npos)
            << e.what();
    }
}
