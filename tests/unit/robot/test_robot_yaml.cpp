// robot.yaml's one reader (robot/robot_yaml.hpp): the shipped robots as their files state
// them, and every required key, bad value and bad joint assignment refused naming file and key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../temp_dir.hpp"
#include "stride/robot/robot_yaml.hpp"

using stride::common::ConfigError;
using stride::robot::loadRobotYaml;
using stride::robot::RobotYaml;

namespace {

std::string shippedYaml(const std::string& robot) {
    return std::string(STRIDE_SOURCE_DIR) + "/config/robots/" + robot + "/robot.yaml";
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The error of loading `text` as a robot.yaml ("" if it loads).
std::string errorOf(const std::string& text, const std::string& dir) {
    const std::string path = dir + "/robot.yaml";
    std::ofstream(path) << text;
    try {
        loadRobotYaml(path);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

// `text` with the first line that starts with `line` (after its indentation) removed.
std::string without(std::string text, const std::string& line) {
    const auto at = text.find("\n" + line);
    if (at == std::string::npos) return text;
    const auto end = text.find('\n', at + 1);
    return text.erase(at, end - at);
}

}  // namespace

TEST(RobotYaml, ReadsTheShippedRobotsAsTheirFilesStateThem) {
    const RobotYaml adult = loadRobotYaml(shippedYaml("adult"));
    EXPECT_EQ(adult.body.name, "adult");
    EXPECT_TRUE(adult.torqueControlled());
    ASSERT_EQ(adult.joint_names.size(), 14u);
    ASSERT_EQ(adult.drives.size(), 14u);
    const int knee = adult.jointIndex("left_knee_pitch");
    ASSERT_GE(knee, 0);
    const auto& d = adult.drives[static_cast<std::size_t>(knee)];
    EXPECT_EQ(d.max_torque_nm, 150.0);
    EXPECT_EQ(d.friction.viscous_nm_s_rad, 0.2);
    EXPECT_EQ(d.friction.coulomb_nm, 0.2);
    EXPECT_EQ(d.friction.static_nm, 0.3);
    EXPECT_EQ(d.friction.stribeck_rad_s, 0.1);  // not in the file: the default
    EXPECT_EQ(d.safe_damping_nm_s_rad, 60.0);
    EXPECT_EQ(adult.servo.battery_voltage_v, 48.0);
    EXPECT_EQ(adult.body.sole_below_ankle_m, 0.05925);
    EXPECT_EQ(adult.body.foot_size_m, (std::vector<double>{0.207, 0.08, 0.02}));
    EXPECT_EQ(adult.imu.position_m, (std::vector<double>{0.0, 0.0, 0.10}));
    EXPECT_EQ(adult.halt_positions_rad[static_cast<std::size_t>(knee)], 0.4);
    EXPECT_EQ(adult.jointIndex("left_knee"), -1);

    const RobotYaml kid = loadRobotYaml(shippedYaml("kid"));
    EXPECT_FALSE(kid.torqueControlled());
    ASSERT_EQ(kid.joint_names.size(), 18u);
    EXPECT_EQ(kid.drives[0].max_torque_nm, 8.0);   // left_hip_yaw: leg group
    EXPECT_EQ(kid.drives[12].max_torque_nm, 3.0);  // left_shoulder_pitch: arm group
    EXPECT_EQ(kid.drives[0].safe_damping_nm_s_rad, 0.0);
    EXPECT_EQ(kid.foot_links[1], "right_foot");
    EXPECT_EQ(kid.imu.link, "imu");
}

// Each of the robot's own figures, removed, is refused naming the key and the file.
TEST(RobotYaml, EveryRequiredKeyIsRefusedWhenMissing) {
    stride::test_util::TempDir dir("robot_description_required");
    const std::string text = readText(shippedYaml("adult"));
    ASSERT_EQ(errorOf(text, dir), "");
    for (const std::string key :
         {"  name:", "  urdf:", "  total_mass_kg:", "  sole_below_ankle_m:", "  foot_size_m:",
          "  foot_centre_offset_m:", "  battery_voltage_v:", "      max_torque_nm:",
          "      torque_constant_nm_per_rad_v:", "      max_velocity_rad_s:",
          "      viscous_friction_nm_s_rad:", "      coulomb_friction_nm:",
          "      static_friction_nm:", "      safe_damping_nm_s_rad:", "    left_knee_pitch:"}) {
        const std::string changed = without(text, key);
        ASSERT_NE(changed, text) << key;
        const std::string msg = errorOf(changed, dir);
        std::string name = key.substr(key.find_first_not_of(' '));
        name.pop_back();  // the ':'
        EXPECT_NE(msg.find(name), std::string::npos) << key << ": " << msg;
        EXPECT_NE(msg.find(dir.str() + "/robot.yaml"), std::string::npos) << msg;
    }
}

// Values out of their declared range, a bad mode, a joint in no group, in two, or unknown.
TEST(RobotYaml, BadValuesAndJointAssignmentsAreRefusedNamingTheKey) {
    stride::test_util::TempDir dir("robot_description_bad");
    const std::string text = readText(shippedYaml("adult"));
    const auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? t : t.replace(at, from.size(), to);
    };
    const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
        {{"max_torque_nm: 60.0", "max_torque_nm: 0.0"}, "max_torque_nm"},
        {{"static_friction_nm: 0.15", "static_friction_nm: -0.1"}, "static_friction_nm"},
        {{"control_mode: torque", "control_mode: current"}, "control_mode"},
        {{"total_mass_kg: 40.752", "total_mass_kg: 1e5"}, "total_mass_kg"},
        {{"foot_size_m: [0.207, 0.08, 0.02]", "foot_size_m: [0.0, 0.08, 0.02]"}, "foot_size_m"},
        {{"foot_size_m: [0.207, 0.08, 0.02]", "foot_size_m: [0.207, 0.08]"}, "foot_size_m"},
        {{"joints: [left_hip_yaw, right_hip_yaw]", "joints: [left_hip_yaw]"}, "right_hip_yaw"},
        {{"joints: [left_hip_yaw, right_hip_yaw]",
          "joints: [left_hip_yaw, right_hip_yaw, left_hip_roll]"},
         "more than one group"},
        {{"joints: [left_hip_yaw, right_hip_yaw]", "joints: [left_hip_yaw, right_hip_yaw, tail]"},
         "'tail'"},
        {{"    left_hip_yaw: 0.0\n", "    left_hip_yaw: 0.0\n    left_wrist: 0.0\n"},
         "positions_rad.left_wrist"},
        {{"foot_links: [left_foot, right_foot]", "foot_links: [left_foot]"}, "foot_links"},
    };
    for (const auto& [edit, expected] : cases) {
        const std::string msg = errorOf(replaced(edit.first, edit.second), dir);
        EXPECT_NE(msg.find(expected), std::string::npos) << edit.second << ": " << msg;
    }
    EXPECT_THROW(loadRobotYaml(dir.str() + "/none.yaml"), ConfigError);
}
