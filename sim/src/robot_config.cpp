#include "stride/sim/robot_config.hpp"

namespace stride::sim {

std::vector<ServoCommand> RobotConfig::haltCommands() const {
    std::vector<ServoCommand> out(joint_names.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
        out[j].position_rad = halt_positions_rad[j];
        out[j].p_gain = halt_p_gains[j];
        out[j].torque_enabled = true;
        if (torqueControlled()) {
            out[j].mode = ServoMode::kDamping;
            out[j].damping_nm_s_rad = drives[j].safe_damping_nm_s_rad;
        }
    }
    return out;
}

RobotConfig loadRobotConfig(const std::string& robot_yaml_path) {
    RobotConfig rc;
    static_cast<robot::RobotYaml&>(rc) = robot::loadRobotYaml(robot_yaml_path);
    for (const auto& d : rc.drives) {
        ServoParams p;
        static_cast<robot::DriveParams&>(p) = d;
        p.ambient_temperature_c = rc.servo.ambient_temperature_c;
        rc.servos.push_back(p);
    }
    return rc;
}

WorldParams worldParamsFromRobotConfig(const RobotConfig& config) {
    WorldParams p;
    p.urdf_path = config.urdf_path;
    p.joint_names = config.joint_names;
    p.servos = config.servos;
    p.battery_voltage_v = config.servo.battery_voltage_v;
    p.imu_link = config.imu.link;
    p.foot_links = config.foot_links;
    p.sole_offset_m = Eigen::Vector3d(0.0, 0.0, -config.body.sole_below_ankle_m);
    p.initial_joint_positions_rad = config.halt_positions_rad;
    return p;
}

}  // namespace stride::sim
