// step_planner's configuration: an empty section gives the kid robot's defaults (one home:
// GaitStepPlannerParams), config/processes.yaml lists only what differs from them, and the checks
// beyond the ranges name their key.
#include <gtest/gtest.h>

#include <string>

#include "step_planner_config.hpp"
#include "stride/common/params.hpp"

namespace sc = stride::common;
namespace sp = stride::planning;
using stride::processes::StepPlannerSettings;
using stride::processes::stepPlannerSettings;

namespace {

std::string error(const std::string& yaml) {
    try {
        const auto c = sc::Config::fromString(yaml, "s.yaml");
        stepPlannerSettings(c);
        c.finish();
    } catch (const sc::ConfigError& e) {
        return e.what();
    }
    return "(no error)";
}

// The value of a dotted key ("lipm.com_height_m") of `c`, if the file has it.
bool lookUp(const sc::Config& c, const std::string& dotted, sc::Config& section, std::string& key) {
    section = c;
    key = dotted;
    for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.')) {
        const std::string head = key.substr(0, dot);
        if (!section.has(head)) return false;
        section = section.section(head);
        key = key.substr(dot + 1);
    }
    return section.has(key);
}

}  // namespace

TEST(StepPlannerConfig, EmptySectionGivesTheKidRobotsDefaults) {
    const auto c = sc::Config::fromString("{}", "s.yaml");
    const StepPlannerSettings s = stepPlannerSettings(c);
    c.finish();
    const auto& p = s.planner.planner;
    EXPECT_EQ(p.lipm.com_height_m, 0.45);  // not the paper's 0.8 (LipmParams)
    EXPECT_EQ(p.nominal.pelvis_width_m, 0.15);
    EXPECT_EQ(p.nominal.limits.step_duration_max_s, 0.7);
    EXPECT_EQ(p.swing.max_height_m, 0.08);
    EXPECT_TRUE(s.planner.switch_on_gait_phase);
    EXPECT_TRUE(s.planner.limit_cycle.enabled);
    EXPECT_FALSE(s.planner.steering_enabled);
    EXPECT_EQ(s.command_timeout_s, 0.5);
}

TEST(StepPlannerConfig, ShippedConfigListsOnlyWhatDiffersFromTheDefaults) {
    const auto all =
        sc::Config::loadFile(std::string(STRIDE_SOURCE_DIR) + "/config/processes.yaml");
    const auto cfg = all.section("step_planner");
    int listed = 0;
    for (const auto& row : sc::paramTable<StepPlannerSettings>()) {
        sc::Config section = cfg;
        std::string key;
        if (!lookUp(cfg, row.name, section, key)) continue;
        ++listed;
        if (row.type == "bool") {
            EXPECT_NE(section.get<bool>(key) ? "true" : "false", row.default_value) << row.name;
        } else if (row.type == "double" || row.type == "int") {
            EXPECT_NE(section.get<double>(key), std::stod(row.default_value)) << row.name;
        }
    }
    // The parameters are all described (each appears once in the table).
    EXPECT_GT(sc::paramTable<StepPlannerSettings>().size(), 35u);
    std::printf("step_planner: %d of %zu described parameters listed in processes.yaml\n", listed,
                sc::paramTable<StepPlannerSettings>().size());
}

TEST(StepPlannerConfig, ChecksBeyondTheRangesNameTheirKey) {
    EXPECT_NE(error("support_switching: phase\n").find("support_switching"), std::string::npos);
    EXPECT_NE(error("nominal: {step_length_min_m: 0.0, step_length_max_m: 0.0}\n")
                  .find("step_length_max_m"),
              std::string::npos);
    EXPECT_NE(error("nominal: {lateral_timing_bound: eq8}\n").find("lateral_timing_bound"),
              std::string::npos);
    EXPECT_NE(error("steering: {enabled: true}\n").find("heading_from_estimator"),
              std::string::npos);
    EXPECT_NE(error("lipm: {com_height_m: 3.0}\n").find("com_height_m"), std::string::npos);
    EXPECT_NE(error("steering: {saturation_deg: 9.0}\n").find("saturation_deg"),
              std::string::npos);  // unknown key: the saturation is saturation_rad
    EXPECT_EQ(error("heading_from_estimator: true\nsteering: {enabled: true}\n"), "(no error)");
}
