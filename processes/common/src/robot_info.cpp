#include "stride/node/robot_info.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stride::node {

RobotInfo loadRobotInfo(const std::string& robot_dir) {
    RobotInfo info;
    info.dir = robot_dir;
    info.urdf_path = (std::filesystem::path(robot_dir) / "robot.urdf").string();
    const std::string yaml_path = (std::filesystem::path(robot_dir) / "robot.yaml").string();
    std::ifstream in(info.urdf_path);
    if (!in) {
        throw common::ConfigError(info.urdf_path +
                                  ": URDF not found (check --robot; expected robot.urdf there)");
    }
    std::stringstream ss;
    ss << in.rdbuf();
    auto model = urdf::parseURDF(ss.str());
    if (!model) {
        throw common::ConfigError(info.urdf_path +
                                  ": malformed URDF (urdfdom could not parse it; the parser's "
                                  "message is above)");
    }
    auto robot_yaml = common::Config::loadFile(yaml_path);
    info.joint_names = robot_yaml.get<std::vector<std::string>>("joints");
    for (const auto& name : info.joint_names) {
        auto joint = model->getJoint(name);
        if (!joint) {
            throw common::ConfigError(yaml_path + ": joints names '" + name +
                                      "', which is not a joint of " + info.urdf_path);
        }
        actuation::JointLimit lim;
        lim.name = name;
        if (joint->limits) {
            lim.lower_rad = joint->limits->lower;
            lim.upper_rad = joint->limits->upper;
            if (joint->limits->velocity > 0) lim.max_velocity_rad_s = joint->limits->velocity;
        }
        info.limits.push_back(lim);
    }
    // Actuators: control mode, and per joint the torque limit (and the safe damping of torque
    // drives) of its servo group. stride::sim::loadRobotConfig checks the groups in full.
    const auto servo = robot_yaml.section("servo");
    const auto mode = servo.get<std::string>("control_mode", "position");
    if (mode != "position" && mode != "torque")
        servo.fail("control_mode", "must be 'position' or 'torque'");
    info.control_mode =
        mode == "torque" ? actuation::ControlMode::kTorque : actuation::ControlMode::kPosition;
    const auto groups = servo.section("groups");
    for (const auto& kv : groups.node()) {
        const auto g = groups.section(kv.first.as<std::string>());
        const double max_torque = g.getInRange("max_torque_nm", 1e-3, 1e4);
        const double damping = info.control_mode == actuation::ControlMode::kTorque
                                   ? g.getInRange("safe_damping_nm_s_rad", 0.0, 1e4)
                                   : 0.0;
        for (const auto& j : g.get<std::vector<std::string>>("joints")) {
            const auto idx = mapJoints(info, {j});
            if (idx[0] < 0) g.fail("joints", "'" + j + "' is not listed in 'joints'");
            info.limits[static_cast<std::size_t>(idx[0])].max_torque_nm = max_torque;
            info.limits[static_cast<std::size_t>(idx[0])].safe_damping_nm_s_rad = damping;
        }
    }
    const auto halt = robot_yaml.section("halt_pose");
    const auto positions = halt.section("positions_rad");
    const auto gains = halt.section("p_gains");
    const double full_gain = servo.getInRange("full_p_gain", 32.0, 1e-3, 1e4);
    for (const auto& name : info.joint_names) {
        info.halt_positions_rad.push_back(positions.get<double>(name));
        info.halt_compliance.push_back(std::clamp(gains.get<double>(name) / full_gain, 0.0, 1.0));
    }
    return info;
}

std::vector<int> mapJoints(const RobotInfo& info, const std::vector<std::string>& names) {
    std::vector<int> idx;
    idx.reserve(names.size());
    for (const auto& n : names) {
        int found = -1;
        for (std::size_t i = 0; i < info.joint_names.size(); ++i) {
            if (info.joint_names[i] == n) found = static_cast<int>(i);
        }
        idx.push_back(found);
    }
    return idx;
}

}  // namespace stride::node
