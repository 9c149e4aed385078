#include "stride/node/robot_info.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stride::node {

RobotInfo loadRobotInfo(const std::string& robot_dir) {
    RobotInfo info;
    static_cast<robot::RobotYaml&>(info) =
        robot::loadRobotYaml((std::filesystem::path(robot_dir) / "robot.yaml").string());
    info.dir = robot_dir;  // as given (--robot)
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
    for (std::size_t j = 0; j < info.joint_names.size(); ++j) {
        const auto& name = info.joint_names[j];
        auto joint = model->getJoint(name);
        if (!joint) {
            throw common::ConfigError(info.file + ": joints names '" + name +
                                      "', which is not a joint of " + info.urdf_path);
        }
        actuation::JointLimit lim;
        lim.name = name;
        if (joint->limits) {
            lim.lower_rad = joint->limits->lower;
            lim.upper_rad = joint->limits->upper;
            if (joint->limits->velocity > 0) lim.max_velocity_rad_s = joint->limits->velocity;
        }
        // The servo group's torque limit, and the safe damping of torque drives.
        lim.max_torque_nm = info.drives[j].max_torque_nm;
        lim.safe_damping_nm_s_rad =
            info.torqueControlled() ? info.drives[j].safe_damping_nm_s_rad : 0.0;
        info.limits.push_back(lim);
        info.halt_compliance.push_back(
            std::clamp(info.halt_p_gains[j] / info.servo.full_p_gain, 0.0, 1.0));
    }
    return info;
}

std::vector<int> mapJoints(const RobotInfo& info, const std::vector<std::string>& names) {
    std::vector<int> idx;
    idx.reserve(names.size());
    for (const auto& n : names) idx.push_back(info.jointIndex(n));
    return idx;
}

}  // namespace stride::node
