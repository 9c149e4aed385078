#include "stride/sim/robot_config.hpp"

#include "stride/common/config.hpp"

#include <filesystem>
#include <map>
#include <set>

namespace stride::sim {

using common::Config;

namespace {

// Reads {joint: value} for every joint and rejects names that are not joints.
std::vector<double> perJoint(const Config& section, const std::vector<std::string>& joints,
                             double lo, double hi) {
    std::vector<double> out;
    out.reserve(joints.size());
    for (const auto& j : joints) out.push_back(section.getInRange(j, lo, hi));
    const std::set<std::string> known(joints.begin(), joints.end());
    for (const auto& kv : section.node()) {
        const auto key = kv.first.as<std::string>();
        if (!known.count(key)) section.fail(key, "is not one of the robot's joints");
    }
    return out;
}

}  // namespace

std::vector<ServoCommand> RobotConfig::haltCommands() const {
    std::vector<ServoCommand> out(joint_names.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
        out[j].position_rad = halt_positions_rad[j];
        out[j].p_gain = halt_p_gains[j];
        out[j].torque_enabled = true;
        if (control_mode == ServoMode::kTorque) {
            out[j].mode = ServoMode::kDamping;
            out[j].damping_nm_s_rad = safe_damping_nm_s_rad[j];
        }
    }
    return out;
}

RobotConfig loadRobotConfig(const std::string& robot_yaml_path) {
    const Config cfg = Config::loadFile(robot_yaml_path);
    RobotConfig rc;
    rc.file = robot_yaml_path;

    const Config robot = cfg.section("robot");
    rc.name = robot.get<std::string>("name");
    const std::filesystem::path dir = std::filesystem::path(robot_yaml_path).parent_path();
    rc.urdf_path = (dir / robot.get<std::string>("urdf")).lexically_normal().string();
    rc.total_mass_kg = robot.getInRange("total_mass_kg", 0.1, 1000.0);
    rc.sole_below_ankle_m =
        robot.getInRange("sole_below_ankle_m", 0.0, 1.0);  // required, as for the controllers
    rc.trunk_link = robot.get<std::string>("trunk_link", "trunk");
    const auto feet = robot.get<std::vector<std::string>>(
        "foot_links", std::vector<std::string>{"left_foot", "right_foot"});
    if (feet.size() != 2) robot.fail("foot_links", "must list exactly two links (left, right)");
    rc.foot_links = {feet[0], feet[1]};

    rc.joint_names = cfg.get<std::vector<std::string>>("joints");
    if (rc.joint_names.empty()) cfg.fail("joints", "must list the robot's joints");
    std::map<std::string, std::size_t> index;
    for (std::size_t j = 0; j < rc.joint_names.size(); ++j) {
        if (!index.emplace(rc.joint_names[j], j).second) {
            cfg.fail("joints", "lists '" + rc.joint_names[j] + "' twice");
        }
    }

    const Config servo = cfg.section("servo");
    const auto mode = servo.get<std::string>("control_mode", "position");
    if (mode != "position" && mode != "torque")
        servo.fail("control_mode", "must be 'position' or 'torque'");
    rc.control_mode = mode == "torque" ? ServoMode::kTorque : ServoMode::kPosition;
    const bool torque = rc.control_mode == ServoMode::kTorque;
    if (torque) rc.safe_damping_nm_s_rad.assign(rc.joint_names.size(), 0.0);
    rc.battery_voltage_v = servo.getInRange("battery_voltage_v", 0.0, 100.0);
    rc.full_p_gain = servo.getInRange("full_p_gain", 32.0, 1e-3, 1e4);  // as node::loadRobotInfo
    const double ambient = servo.getInRange("ambient_temperature_c", 25.0, -50.0, 100.0);
    const Config groups = servo.section("groups");
    rc.servos.assign(rc.joint_names.size(), ServoParams{});
    std::vector<bool> assigned(rc.joint_names.size(), false);
    for (const auto& kv : groups.node()) {
        const auto gname = kv.first.as<std::string>();
        const Config g = groups.section(gname);
        ServoParams p;
        p.torque_constant_nm_per_rad_v = g.getInRange("torque_constant_nm_per_rad_v", 0.0, 100.0);
        p.max_torque_nm = g.getInRange("max_torque_nm", 1e-3, 1e4);  // as node::loadRobotInfo
        p.max_velocity_rad_s = g.getInRange("max_velocity_rad_s", 1e-3, 1000.0);
        p.nominal_voltage_v = g.getInRange("nominal_voltage_v", p.nominal_voltage_v, 1e-3, 100.0);
        p.viscous_friction_nm_s_rad = g.getInRange("viscous_friction_nm_s_rad", 0.0, 100.0);
        p.coulomb_friction_nm = g.getInRange("coulomb_friction_nm", 0.0, 100.0);
        p.static_friction_nm = g.getInRange("static_friction_nm", 0.0, 100.0);
        p.stribeck_velocity_rad_s =
            g.getInRange("stribeck_velocity_rad_s", p.stribeck_velocity_rad_s, 1e-6, 100.0);
        p.position_resolution_rad =
            g.getInRange("position_resolution_rad", p.position_resolution_rad, 0.0, 1.0);
        p.heating_c_per_nm2 = g.getInRange("heating_c_per_nm2", p.heating_c_per_nm2, 0.0, 1000.0);
        p.thermal_time_constant_s =
            g.getInRange("thermal_time_constant_s", p.thermal_time_constant_s, 1e-3, 1e6);
        p.ambient_temperature_c = ambient;
        const double damping = torque ? g.getInRange("safe_damping_nm_s_rad", 0.0, 1e4) : 0.0;
        for (const auto& j : g.get<std::vector<std::string>>("joints")) {
            auto it = index.find(j);
            if (it == index.end()) g.fail("joints", "'" + j + "' is not listed in 'joints'");
            if (assigned[it->second]) g.fail("joints", "'" + j + "' is in more than one group");
            rc.servos[it->second] = p;
            if (torque) rc.safe_damping_nm_s_rad[it->second] = damping;
            assigned[it->second] = true;
        }
    }
    for (std::size_t j = 0; j < assigned.size(); ++j) {
        if (!assigned[j])
            servo.fail("groups", "joint '" + rc.joint_names[j] + "' is in no servo group");
    }

    const Config halt = cfg.section("halt_pose");
    rc.halt_positions_rad = perJoint(halt.section("positions_rad"), rc.joint_names, -3.5, 3.5);
    rc.halt_p_gains = perJoint(halt.section("p_gains"), rc.joint_names, 0.0, 1000.0);

    const Config imu = cfg.optionalSection("imu");
    rc.imu_link = imu.get<std::string>("link", "imu");
    return rc;
}

WorldParams worldParamsFromRobotConfig(const RobotConfig& config) {
    WorldParams p;
    p.urdf_path = config.urdf_path;
    p.joint_names = config.joint_names;
    p.servos = config.servos;
    p.battery_voltage_v = config.battery_voltage_v;
    p.imu_link = config.imu_link;
    p.foot_links = config.foot_links;
    p.sole_offset_m = Eigen::Vector3d(0.0, 0.0, -config.sole_below_ankle_m);
    p.initial_joint_positions_rad = config.halt_positions_rad;
    return p;
}

}  // namespace stride::sim
