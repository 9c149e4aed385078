#pragma once
// Reads the parts of config/robots/<name>/robot.yaml the simulator needs: URDF path, joint order,
// servo parameters per joint group, battery voltage, halt pose and its p gains, IMU and foot
// links. Errors are stride::common::ConfigError naming the file, the key and the reason.

#include "stride/sim/servo_model.hpp"
#include "stride/sim/types.hpp"
#include "stride/sim/world.hpp"

#include <array>
#include <string>
#include <vector>

namespace stride::sim {

struct RobotConfig {
    std::string file;  // robot.yaml it was read from
    std::string name;
    std::string urdf_path;  // resolved against the YAML file's folder
    double total_mass_kg = 0.0;
    std::vector<std::string> joint_names;
    std::vector<ServoParams> servos;  // per joint, joint order
    // servo.control_mode: kPosition (position servos, the kid robot) or kTorque (torque-
    // controlled drives, the adult robot).
    ServoMode control_mode = ServoMode::kPosition;
    // Torque drives: servo.groups.*.safe_damping_nm_s_rad per joint (the damping mode the driver
    // falls back to); empty for position servos.
    std::vector<double> safe_damping_nm_s_rad;
    double battery_voltage_v = 15.0;
    double full_p_gain = 32.0;
    std::vector<double> halt_positions_rad;  // joint order
    std::vector<double> halt_p_gains;        // joint order
    std::string imu_link = "imu";
    std::string trunk_link = "trunk";
    std::array<std::string, 2> foot_links = {"left_foot", "right_foot"};
    double sole_below_ankle_m = 0.039;

    // The actuators' power-on command: position servos hold the halt pose with the halt p gains;
    // torque drives are in their damping mode (safe_damping_nm_s_rad). Torque on.
    std::vector<ServoCommand> haltCommands() const;
};

// Throws stride::common::ConfigError (file, key, reason) for a missing file, missing keys, wrong
// types, out-of-range values, or joints that are missing from / unknown to a group or pose.
// Keys this reader does not use are left to other readers (no finish()).
RobotConfig loadRobotConfig(const std::string& robot_yaml_path);

// WorldParams for this robot: URDF, joints, servos, voltage, IMU and foot links, sole offset,
// initial pose = halt pose. Everything else keeps its WorldParams default.
WorldParams worldParamsFromRobotConfig(const RobotConfig& config);

}  // namespace stride::sim
