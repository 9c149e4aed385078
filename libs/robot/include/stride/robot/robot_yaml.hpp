#pragma once
// config/robots/<name>/robot.yaml, the one reader: what the simulator (sim::loadRobotConfig) and
// the process adapters (node::loadRobotInfo) know of the robot besides its URDF. Each section's
// scalar keys are declared once, with default, range, unit and doc, in a params struct below;
// the keys without a default (the robot's own figures, which no default would describe) are
// required. Errors are common::ConfigError naming the file, the key and the reason. Keys no one
// reads (the documentation's, e.g. height_m, imu.parent_link) are not refused (no finish()).

#include <array>
#include <numbers>
#include <string>
#include <vector>

#include "stride/actuation/command_guard.hpp"
#include "stride/actuation/drive_friction.hpp"
#include "stride/common/config.hpp"

namespace stride::robot {

/// robot.yaml `robot:` — the body, the feet and the sole.
struct BodyParams {
    std::string name;                 ///< required
    std::string urdf;                 ///< required; relative to robot.yaml's folder
    double total_mass_kg = 0.0;       ///< required
    double sole_below_ankle_m = 0.0;  ///< required: the sole plane below the ankle point
    /// The foot's collision box (length, width, thickness) and its centre in the foot frame.
    std::vector<double> foot_size_m = {0.0, 0.0, 0.0};
    std::vector<double> foot_centre_offset_m = {0.0, 0.0, 0.0};
    std::string trunk_link = "trunk";

    template <class V>
    void describe(V& v) {
        v.text("name", name, "robot name (required)");
        v.text("urdf", urdf, "URDF file, relative to robot.yaml (required)");
        v.param("total_mass_kg", total_mass_kg, {0.1, 1000.0}, "kg", "total mass (required)");
        v.param("sole_below_ankle_m", sole_below_ankle_m, {0.0, 1.0}, "m",
                "sole plane below the ankle point, foot frame (required)");
        v.vector("foot_size_m", foot_size_m, {0.0, 1.0}, "m",
                 "foot box length, width, thickness (required)");
        v.vector("foot_centre_offset_m", foot_centre_offset_m, {-1.0, 1.0}, "m",
                 "foot box centre in the foot frame (required)");
        v.text("trunk_link", trunk_link, "the trunk's URDF link");
    }
};

/// robot.yaml `servo:` — the actuators as a whole.
struct ServoBusParams {
    actuation::ControlMode control_mode = actuation::ControlMode::kPosition;
    double battery_voltage_v = 15.0;  ///< required
    double full_p_gain = 32.0;
    double ambient_temperature_c = 25.0;

    template <class V>
    void describe(V& v) {
        v.choice("control_mode", control_mode,
                 {{"position", actuation::ControlMode::kPosition},
                  {"torque", actuation::ControlMode::kTorque}},
                 "position servos (eq. 1 of the fused-angle paper) or torque drives");
        v.param("battery_voltage_v", battery_voltage_v, {0.0, 100.0}, "V",
                "supply voltage V_B (required)");
        v.param("full_p_gain", full_p_gain, {1e-3, 1e4}, "", "servo P gain at compliance 1");
        v.param("ambient_temperature_c", ambient_temperature_c, {-50.0, 100.0}, "degC",
                "the drives' winding temperature at rest");
    }
};

/// One group of robot.yaml `servo.groups` (every joint of the group has these drives). The
/// defaults are the kid's leg servo (MX-106 class).
struct DriveParams {
    double torque_constant_nm_per_rad_v = 0.196;  ///< K_c of eq. (1); required
    double max_torque_nm = 8.0;                   ///< stall torque at nominal_voltage_v; required
    double max_velocity_rad_s = 5.5;              ///< no-load speed at nominal_voltage_v; required
    double nominal_voltage_v = 15.0;
    actuation::DriveFriction friction{0.15, 0.06, 0.10, 0.1};  ///< eq. (2); α1..α3 required
    double position_resolution_rad = 2.0 * std::numbers::pi / 4096.0;  ///< encoder step; 0: exact
    double heating_c_per_nm2 = 2.0;
    double thermal_time_constant_s = 300.0;
    double safe_damping_nm_s_rad = 0.0;  ///< torque drives' damping mode; required for them

    template <class V>
    void describe(V& v) {
        v.param("torque_constant_nm_per_rad_v", torque_constant_nm_per_rad_v, {0.0, 100.0},
                "N m/(rad V)", "K_c of eq. (1) (0: no position servo)");
        v.param("max_torque_nm", max_torque_nm, {1e-3, 1e4}, "N m",
                "stall torque at nominal_voltage_v (torque drives: the clamp)");
        v.param("max_velocity_rad_s", max_velocity_rad_s, {1e-3, 1000.0}, "rad/s",
                "no-load speed at nominal_voltage_v");
        v.param("nominal_voltage_v", nominal_voltage_v, {1e-3, 100.0}, "V",
                "voltage at which the two figures above hold");
        friction.describe(v);
        v.param("position_resolution_rad", position_resolution_rad, {0.0, 1.0}, "rad",
                "encoder step (0: exact)");
        v.param("heating_c_per_nm2", heating_c_per_nm2, {0.0, 1000.0}, "degC/(N m)^2",
                "steady-state winding temperature rise per squared torque");
        v.param("thermal_time_constant_s", thermal_time_constant_s, {1e-3, 1e6}, "s",
                "winding temperature time constant");
        v.param("safe_damping_nm_s_rad", safe_damping_nm_s_rad, {0.0, 1e4}, "N m s/rad",
                "torque drives: the damping mode of a timeout, NaN or e-stop");
    }
};

/// robot.yaml `imu:` — the IMU board's URDF link and its nominal mounting on the trunk.
struct ImuMountParams {
    std::string link = "imu";
    std::vector<double> position_m = {0.0, 0.0, 0.0};
    std::vector<double> rpy_rad = {0.0, 0.0, 0.0};

    template <class V>
    void describe(V& v) {
        v.text("link", link, "URDF link of the IMU board");
        v.vector("position_m", position_m, {-10.0, 10.0}, "m", "in the trunk frame");
        v.vector("rpy_rad", rpy_rad, {-7.0, 7.0}, "rad",
                 "IMU axes relative to the trunk's (ZYX: R = Rz Ry Rx)");
    }
};

struct RobotYaml {
    std::string dir;        ///< the robot's folder (robot.yaml's)
    std::string file;       ///< robot.yaml it was read from
    std::string urdf_path;  ///< BodyParams::urdf resolved against dir
    BodyParams body;
    std::array<std::string, 2> foot_links = {"left_foot", "right_foot"};
    std::vector<std::string> joint_names;  ///< canonical order of every joint array
    ServoBusParams servo;
    std::vector<DriveParams> drives;         ///< per joint, joint order
    std::vector<double> halt_positions_rad;  ///< halt_pose.positions_rad, joint order
    std::vector<double> halt_p_gains;        ///< halt_pose.p_gains, joint order
    ImuMountParams imu;

    bool torqueControlled() const { return servo.control_mode == actuation::ControlMode::kTorque; }
    /// Index of `name` in joint_names, -1 where unknown.
    int jointIndex(const std::string& name) const;
};

/// Reads a robot.yaml (config/robots/<name>/robot.yaml). Throws common::ConfigError (file, key,
/// reason) for a missing file or required key, a wrong type, a value out of range, a joint listed
/// twice, in no servo group or in two, or a halt pose entry that is not a joint.
RobotYaml loadRobotYaml(const std::string& robot_yaml_path);

}  // namespace stride::robot
