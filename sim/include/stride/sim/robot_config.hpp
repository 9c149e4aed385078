#pragma once
// The simulator's view of config/robots/<name>/robot.yaml: the one reader's description
// (robot::loadRobotYaml, shared with the process adapters) plus each joint's servo model
// parameters. Errors are stride::common::ConfigError naming the file, the key and the reason.

#include "stride/robot/robot_yaml.hpp"
#include "stride/sim/servo_model.hpp"
#include "stride/sim/types.hpp"
#include "stride/sim/world.hpp"

#include <string>
#include <vector>

namespace stride::sim {

struct RobotConfig : robot::RobotYaml {
    std::vector<ServoParams> servos;  // per joint, joint order: the drive group's, at the ambient

    // The actuators' power-on command: position servos hold the halt pose with the halt p gains;
    // torque drives are in their damping mode (safe_damping_nm_s_rad). Torque on.
    std::vector<ServoCommand> haltCommands() const;
};

// Throws stride::common::ConfigError (file, key, reason) for a missing file, missing keys, wrong
// types, out-of-range values, or joints that are missing from / unknown to a group or pose.
RobotConfig loadRobotConfig(const std::string& robot_yaml_path);

// WorldParams for this robot: URDF, joints, servos, voltage, IMU and foot links, sole offset,
// initial pose = halt pose. Everything else keeps its WorldParams default.
WorldParams worldParamsFromRobotConfig(const RobotConfig& config);

}  // namespace stride::sim
