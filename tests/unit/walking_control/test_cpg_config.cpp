// walking_control's CPG settings (cpg_config.hpp): an empty section gives the libraries' defaults
// (the CPG's blends as the group runs them), the step plan follower's step scale follows the
// command map, and out-of-range values name their key.
#include <gtest/gtest.h>

#include <string>

#include "cpg_config.hpp"

namespace sc = stride::common;
namespace wc = stride::walking_control;

namespace {
std::string error(const std::string& yaml) {
    try {
        const auto c = sc::Config::fromString(yaml, "w.yaml");
        wc::cpgControlSettings(c, true);
        c.finish();
    } catch (const sc::ConfigError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST(CpgConfig, EmptySectionGivesTheLibraryDefaults) {
    const auto c = sc::Config::fromString("{}", "w.yaml");
    const auto s = wc::cpgControlSettings(c, false);
    c.finish();
    EXPECT_FALSE(s.walk_enabled);  // the controller `halt`
    EXPECT_EQ(s.cpg.start_blend_phase_rad, 3.14159);
    EXPECT_EQ(s.cpg.stop_blend_phase_rad, 6.28318);  // two steps, as the group has run
    EXPECT_EQ(s.joint_command.startup_blend_s, 1.0);
    EXPECT_EQ(s.joint_command.acceleration_filter_s, 0.02);
    EXPECT_FALSE(s.feedback_enabled);
    EXPECT_FALSE(s.step_plan_enabled);
    // A unit gait command's step at the nominal rate: 0.20 m/s / 2 steps/s.
    EXPECT_DOUBLE_EQ(s.step_plan.coupling.forward_step_per_unit_m, 0.1);
    EXPECT_EQ(s.step_plan.nominal_frequency_steps_s, s.cpg.frequency_steps_s);
}

TEST(CpgConfig, TheStepScaleFollowsTheCommandMapAndTheRate) {
    const auto c = sc::Config::fromString(
        "cpg: {frequency_steps_s: 2.5}\ncommand_map: {max_sideways_m_s: 0.1}\n", "w.yaml");
    const auto s = wc::cpgControlSettings(c, true);
    c.finish();
    EXPECT_DOUBLE_EQ(s.step_plan.coupling.sideways_step_per_unit_m, 0.1 / 2.5);
    EXPECT_EQ(s.step_plan.nominal_frequency_steps_s, 2.5);
}

TEST(CpgConfig, OutOfRangeValuesNameTheirKey) {
    EXPECT_NE(error("startup_blend_s: 20.0\n").find("startup_blend_s"), std::string::npos);
    EXPECT_NE(error("acceleration_filter_s: -1.0\n").find("acceleration_filter_s"),
              std::string::npos);
    EXPECT_NE(error("cpg: {stop_blend_phase_rad: 0.0}\n").find("stop_blend_phase_rad"),
              std::string::npos);
    EXPECT_NE(error("step_plan: {max_step_offset: 3.0}\n").find("max_step_offset"),
              std::string::npos);
    EXPECT_EQ(error("cpg: {stop_blend_phase_rad: 3.14159}\n"), "(no error)");
}
