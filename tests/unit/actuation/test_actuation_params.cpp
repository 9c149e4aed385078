// The servo driver's parameters as declared (describe()): CommandGuardParams with its torque:
// limits, ActuatorParams (eq. 3) and an actuator group's override over the base values.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "stride/actuation/actuator_control.hpp"
#include "stride/actuation/command_guard.hpp"
#include "stride/common/config.hpp"
#include "stride/common/params.hpp"

using namespace stride;

TEST(ActuationParams, GuardKeysAndTheTorqueSectionAreReadWithTheirRanges) {
    const auto c = common::Config::fromString(
        "command_timeout_s: 0.2\ntorque:\n  max_stiffness_nm_rad: 500\n");
    const auto p = common::readParams<actuation::CommandGuardParams>(c);
    EXPECT_EQ(p.command_timeout_s, 0.2);
    EXPECT_EQ(p.torque.max_stiffness_nm_rad, 500.0);
    const actuation::CommandGuardParams d;
    EXPECT_EQ(p.safe_compliance, d.safe_compliance);  // not given: the member's default
    EXPECT_EQ(p.torque.max_damping_nm_s_rad, d.torque.max_damping_nm_s_rad);
    c.finish();  // every key given was read
    EXPECT_THROW(common::readParams<actuation::CommandGuardParams>(
                     common::Config::fromString("torque: {max_damping_nm_s_rad: -1}\n")),
                 common::ConfigError);
    EXPECT_THROW(common::readParams<actuation::CommandGuardParams>(
                     common::Config::fromString("command_timeout_s: 0.001\n")),
                 common::ConfigError);
    const auto table = common::paramTable<actuation::CommandGuardParams>();
    std::vector<std::string> names;
    for (const auto& r : table) names.push_back(r.name);
    EXPECT_EQ(names, (std::vector<std::string>{"command_timeout_s", "safe_compliance",
                                               "max_step_rad", "torque.max_stiffness_nm_rad",
                                               "torque.max_damping_nm_s_rad"}));
}

TEST(ActuationParams, AGroupOverridesOnlyTheKeysItGives) {
    const auto base = common::readParams<actuation::ActuatorParams>(
        common::Config::fromString("a0_rad_per_nm_v: 5.1\na3_rad_v: 0.51\nfull_p_gain: 30\n"));
    EXPECT_EQ(base.a0_rad_per_nm_v, 5.1);
    EXPECT_EQ(base.min_p_gain, actuation::ActuatorParams{}.min_p_gain);
    const auto arm =
        common::readParams(common::Config::fromString("a0_rad_per_nm_v: 13.6\n"), base);
    EXPECT_EQ(arm.a0_rad_per_nm_v, 13.6);
    EXPECT_EQ(arm.a3_rad_v, 0.51);
    EXPECT_EQ(arm.full_p_gain, 30.0);
    EXPECT_EQ(common::paramTable<actuation::ActuatorParams>().size(), 8u);
    EXPECT_THROW(common::readParams<actuation::ActuatorParams>(
                     common::Config::fromString("stribeck_velocity_rad_s: 0\n")),
                 common::ConfigError);
}
