#include "stride/robot/robot_yaml.hpp"

#include <filesystem>
#include <initializer_list>
#include <map>
#include <set>

#include "stride/common/params.hpp"

namespace stride::robot {

using common::Config;

namespace {

// The keys of a section that have no meaningful default: the robot's own figures.
void require(const Config& c, std::initializer_list<const char*> keys) {
    for (const char* k : keys)
        if (!c.has(k)) c.fail(k, "missing required key");
}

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

int RobotYaml::jointIndex(const std::string& name) const {
    for (std::size_t i = 0; i < joint_names.size(); ++i)
        if (joint_names[i] == name) return static_cast<int>(i);
    return -1;
}

RobotYaml loadRobotYaml(const std::string& robot_yaml_path) {
    RobotYaml d;
    d.file = robot_yaml_path;
    const std::filesystem::path dir = std::filesystem::path(robot_yaml_path).parent_path();
    d.dir = dir.string();
    const Config cfg = Config::loadFile(d.file);

    const Config body = cfg.section("robot");
    require(body, {"name", "urdf", "total_mass_kg", "sole_below_ankle_m", "foot_size_m",
                   "foot_centre_offset_m"});
    d.body = common::readParams<BodyParams>(body);
    if (!(d.body.foot_size_m[0] > 0.0 && d.body.foot_size_m[1] > 0.0))
        body.fail("foot_size_m", "the sole must have a positive length and width");
    d.urdf_path = (dir / d.body.urdf).lexically_normal().string();
    const auto feet = body.get<std::vector<std::string>>(
        "foot_links", std::vector<std::string>(d.foot_links.begin(), d.foot_links.end()));
    if (feet.size() != 2) body.fail("foot_links", "must list exactly two links (left, right)");
    d.foot_links = {feet[0], feet[1]};

    d.joint_names = cfg.get<std::vector<std::string>>("joints");
    if (d.joint_names.empty()) cfg.fail("joints", "must list the robot's joints");
    std::map<std::string, std::size_t> index;
    for (std::size_t j = 0; j < d.joint_names.size(); ++j)
        if (!index.emplace(d.joint_names[j], j).second)
            cfg.fail("joints", "lists '" + d.joint_names[j] + "' twice");

    const Config servo = cfg.section("servo");
    require(servo, {"battery_voltage_v"});
    d.servo = common::readParams<ServoBusParams>(servo);
    const Config groups = servo.section("groups");
    d.drives.assign(d.joint_names.size(), DriveParams{});
    std::vector<bool> assigned(d.joint_names.size(), false);
    for (const auto& kv : groups.node()) {
        const Config g = groups.section(kv.first.as<std::string>());
        require(g, {"torque_constant_nm_per_rad_v", "max_torque_nm", "max_velocity_rad_s",
                    "viscous_friction_nm_s_rad", "coulomb_friction_nm", "static_friction_nm"});
        if (d.torqueControlled()) require(g, {"safe_damping_nm_s_rad"});
        const auto p = common::readParams<DriveParams>(g);
        for (const auto& j : g.get<std::vector<std::string>>("joints")) {
            const auto it = index.find(j);
            if (it == index.end()) g.fail("joints", "'" + j + "' is not listed in 'joints'");
            if (assigned[it->second]) g.fail("joints", "'" + j + "' is in more than one group");
            d.drives[it->second] = p;
            assigned[it->second] = true;
        }
    }
    for (std::size_t j = 0; j < assigned.size(); ++j)
        if (!assigned[j])
            servo.fail("groups", "joint '" + d.joint_names[j] + "' is in no servo group");

    const Config halt = cfg.section("halt_pose");
    d.halt_positions_rad = perJoint(halt.section("positions_rad"), d.joint_names, -3.5, 3.5);
    d.halt_p_gains = perJoint(halt.section("p_gains"), d.joint_names, 0.0, 1000.0);

    d.imu = common::readParams<ImuMountParams>(cfg.optionalSection("imu"));
    return d;
}

}  // namespace stride::robot
