#include "stride/sim/initial_motion.hpp"

namespace stride::sim {

void readInitialMotion(const common::Config& section, WorldParams& wp) {
    if (!section.get<bool>("enabled", false)) return;
    const std::size_t n = wp.joint_names.size();
    InitialMotion& m = wp.initial_motion;
    m.enabled = true;
    const auto foot = section.get<std::string>("stance_foot", "left");
    if (foot != "left" && foot != "right") section.fail("stance_foot", "must be left or right");
    m.stance_foot = foot == "left" ? 0 : 1;
    const auto xy_yaw = section.getVector("foot_xy_yaw", 3, {0.0, 0.0, 0.0});
    wp.initial_base_xy_yaw = Eigen::Vector3d(xy_yaw[0], xy_yaw[1], xy_yaw[2]);
    wp.initial_joint_positions_rad = section.getVector("joint_positions_rad", n, {});
    m.joint_velocities_rad_s = section.getVector("joint_velocities_rad_s", n, {});
    m.hold_until_torque_command =
        section.get<bool>("hold_until_torque_command", m.hold_until_torque_command);
    m.min_hold_s = section.getInRange("min_hold_s", m.min_hold_s, 0.0, 10.0);
}

}  // namespace stride::sim
