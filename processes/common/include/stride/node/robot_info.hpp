#pragma once
// What the process adapters need to know of the robot: joint order, joint limits (from the URDF)
// and robot.yaml. Loading only; no algorithm.

#include <string>
#include <vector>

#include "stride/actuation/command_guard.hpp"
#include "stride/common/config.hpp"

namespace stride::node {

struct RobotInfo {
    std::string dir;
    std::string urdf_path;
    std::vector<std::string> joint_names;       // canonical order of every joint array
    std::vector<actuation::JointLimit> limits;  // same order; torque limits (servo.groups
                                                // max_torque_nm) and, for torque robots, the
                                                // drives' safe damping
    actuation::ControlMode control_mode = actuation::ControlMode::kPosition;  // servo.control_mode
    std::vector<double> halt_positions_rad;  // robot.yaml halt_pose, same order
    std::vector<double> halt_compliance;     // halt_pose p_gains / servo.full_p_gain
};

// Reads <dir>/robot.urdf (urdfdom) and the `joints` list (canonical order) of <dir>/robot.yaml.
// Throws ConfigError naming the file and the problem (missing file, malformed URDF, unknown joint).
RobotInfo loadRobotInfo(const std::string& robot_dir);

// Index of each name of `names` in `info.joint_names`, -1 where unknown.
std::vector<int> mapJoints(const RobotInfo& info, const std::vector<std::string>& names);

}  // namespace stride::node
