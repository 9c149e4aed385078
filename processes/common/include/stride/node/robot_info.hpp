#pragma once
// What the process adapters need to know of the robot: robot.yaml as the one reader reads it
// (robot::RobotYaml, shared with the simulator) plus the joint limits of the URDF.
// Loading only; no algorithm.

#include <string>
#include <vector>

#include "stride/actuation/command_guard.hpp"
#include "stride/common/config.hpp"
#include "stride/robot/robot_yaml.hpp"

namespace stride::node {

struct RobotInfo : robot::RobotYaml {
    std::vector<actuation::JointLimit> limits;  // joint order; torque limits (servo.groups
                                                // max_torque_nm) and, for torque robots, the
                                                // drives' safe damping
    std::vector<double> halt_compliance;        // halt_pose p_gains / servo.full_p_gain
};

// Reads <dir>/robot.yaml (robot::loadRobotYaml) and the URDF it names (urdfdom) for the
// joint limits. Throws ConfigError naming the file and the problem (missing file, malformed URDF,
// unknown joint).
RobotInfo loadRobotInfo(const std::string& robot_dir);

// Index of each name of `names` in `info.joint_names`, -1 where unknown.
std::vector<int> mapJoints(const RobotInfo& info, const std::vector<std::string>& names);

}  // namespace stride::node
