// config/processes.yaml and its overlays against state_estimator's params (one home per default:
// the params structs' member initializers). The base file lists only what differs from a default
// (calibration_file "" excepted: the documented hook that tests and the calibration scenario
// replace), and every key of the section, base or overlay, is declared and in range.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "state_estimator.hpp"
#include "stride/common/config.hpp"
#include "stride/common/params.hpp"
#include "stride/node/options.hpp"

namespace sc = stride::common;
using stride::processes::StateEstimatorProcessParams;

namespace {

const std::string kRoot = STRIDE_SOURCE_DIR;

// name -> value as paramTable prints it, for a params instance.
std::map<std::string, std::string> values(StateEstimatorProcessParams p) {
    std::vector<sc::ParamInfo> rows;
    sc::detail::ParamLister lister(rows);
    p.describe(lister);
    std::map<std::string, std::string> out;
    for (const auto& r : rows) out[r.name] = r.default_value;
    return out;
}

// Whether the dotted key ("attitude.kp_per_s") is written in `section`. (No Config assignment:
// it would assign the yaml-cpp node it refers to.)
bool written(const sc::Config& section, const std::vector<std::string>& parts, std::size_t i = 0) {
    if (!section.has(parts[i])) return false;
    return i + 1 == parts.size() || written(section.optionalSection(parts[i]), parts, i + 1);
}

bool written(const sc::Config& section, const std::string& dotted) {
    std::stringstream ss(dotted);
    std::vector<std::string> parts;
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    return written(section, parts);
}

// The section of `overlays` merged over processes.yaml, read as the process reads it (node
// options, then the params), with finish(): an unknown key throws.
StateEstimatorProcessParams readChecked(const std::vector<std::string>& overlays) {
    stride::node::ProcessArgs args;
    args.config_path = kRoot + "/config/processes.yaml";
    args.config_overlays = overlays;
    const auto section = stride::node::loadProcessSection(args, "state_estimator");
    stride::node::nodeOptions("state_estimator", args, section);
    auto p = sc::readParams<StateEstimatorProcessParams>(section);
    section.finish();
    return p;
}

}  // namespace

TEST(StateEstimatorConfig, ProcessesYamlListsOnlyWhatDiffersFromTheDefaults) {
    const auto section =
        sc::Config::loadFile(kRoot + "/config/processes.yaml").section("state_estimator");
    const auto defaults = values({});
    const auto in_yaml = values(readChecked({}));
    std::vector<std::string> listed;
    for (const auto& [name, value] : in_yaml) {
        if (!written(section, name)) continue;
        listed.push_back(name);
        if (name == "calibration_file") continue;
        EXPECT_NE(value, defaults.at(name))
            << "state_estimator." << name << " is listed with its default " << value
            << ": drop it from config/processes.yaml (its home is the params struct)";
    }
    std::string s;
    for (const auto& n : listed) s += " " + n;
    std::printf("config/processes.yaml state_estimator lists:%s\n", s.c_str());
}

TEST(StateEstimatorConfig, EveryOverlayKeyIsADeclaredParameterInRange) {
    int overlays = 0;
    for (const auto& e : std::filesystem::directory_iterator(kRoot + "/config/overlays")) {
        if (e.path().extension() != ".yaml") continue;
        ++overlays;
        EXPECT_NO_THROW(readChecked({e.path().string()})) << e.path();
    }
    EXPECT_GT(overlays, 0);
}
