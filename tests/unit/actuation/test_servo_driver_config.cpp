// config/processes.yaml's servo_driver section against processes::ServoDriverParams (one home per
// default: the member initializers): every scalar it sets is a declared parameter (or rate_hz,
// tick_on, the actuator_groups list) and differs from its default.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "servo_driver.hpp"
#include "stride/common/config.hpp"
#include "stride/common/params.hpp"

namespace {

// Dotted key -> scalar text of every leaf under `n` (lists are leaves, skipped).
void leaves(const YAML::Node& n, const std::string& prefix,
            std::map<std::string, std::string>& out) {
    for (const auto& kv : n) {
        const std::string key = prefix + kv.first.as<std::string>();
        if (kv.second.IsMap())
            leaves(kv.second, key + ".", out);
        else if (kv.second.IsScalar())
            out[key] = kv.second.as<std::string>();
    }
}

}  // namespace

TEST(ServoDriverConfig, ProcessesYamlListsOnlyDeclaredKeysThatDifferFromTheDefaults) {
    const auto section =
        stride::common::Config::loadFile(std::string(STRIDE_SOURCE_DIR) + "/config/processes.yaml")
            .section("servo_driver");
    std::map<std::string, std::string> set;
    leaves(section.node(), "", set);
    std::map<std::string, double> defaults;
    for (const auto& row : stride::common::paramTable<stride::processes::ServoDriverParams>())
        defaults[row.name] = std::stod(row.default_value);
    int compared = 0;
    for (const auto& [key, text] : set) {
        if (key == "rate_hz" || key == "tick_on") continue;  // node::nodeOptions' keys
        ASSERT_TRUE(defaults.count(key))
            << "servo_driver." << key << " is not a declared parameter";
        EXPECT_NE(std::stod(text), defaults.at(key))
            << "servo_driver." << key << " is listed with its default: drop it from processes.yaml";
        ++compared;
    }
    EXPECT_GT(compared, 0);
}
